#include "io/detail/serialise.h"

#include <cstring>
#include <type_traits>

#include "grasp/model/error.h"

namespace grasp::detail {
namespace {

constexpr std::uint32_t kMagic = 0x50535247;  // "GRSP"
constexpr std::uint32_t kVersion = 1;

class Writer {
 public:
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const char*>(&v);
    out_.append(p, sizeof v);
  }
  void u64(std::uint64_t v) { pod(v); }
  void f64(double v) { pod(v); }
  void str(const std::string& s) {
    u64(s.size());
    out_ += s;
  }
  void vec(const Vec3& v) {
    for (int i = 0; i < 3; ++i) f64(v[i]);
  }
  void vec2(const Vec2& v) {
    f64(v.x());
    f64(v.y());
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

class Reader {
 public:
  Reader(std::string_view bytes, const std::string& file) : in_(bytes), file_(file) {}
  template <class T>
  T pod() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T v;
    std::memcpy(&v, in_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  std::uint64_t u64() { return pod<std::uint64_t>(); }
  double f64() { return pod<double>(); }
  bool flag() { return pod<std::uint8_t>() != 0; }
  // A count of items of at least `item_bytes` each: never more than the bytes left allow.
  std::size_t count(std::size_t item_bytes) {
    const std::uint64_t n = u64();
    if (item_bytes > 0 && n > (in_.size() - at_) / item_bytes) bad();
    return static_cast<std::size_t>(n);
  }
  std::string str() {
    const std::size_t n = count(1);
    std::string s(in_.substr(at_, n));
    at_ += n;
    return s;
  }
  Vec3 vec() {
    Vec3 v;
    for (int i = 0; i < 3; ++i) v[i] = f64();
    return v;
  }
  Vec2 vec2() {
    const double x = f64();
    return {x, f64()};
  }
  int index() { return static_cast<int>(pod<std::int32_t>()); }
  [[nodiscard]] bool done() const { return at_ == in_.size(); }
  [[noreturn]] void bad() const {
    throw Error(file_, "the isolated reader's answer is damaged (at byte " + std::to_string(at_) +
                           " of " + std::to_string(in_.size()) + ")");
  }

 private:
  void need(std::size_t n) const {
    if (in_.size() - at_ < n) bad();
  }
  std::string_view in_;
  std::size_t at_ = 0;
  const std::string& file_;
};

void write_range(Writer& w, const AngularRange& r) {
  w.f64(r.start);
  w.f64(r.span);
}
AngularRange read_range(Reader& r) {
  AngularRange a;
  a.start = r.f64();
  a.span = r.f64();
  return a;
}

void write_surface(Writer& w, const Surface& s) {
  w.pod(static_cast<std::uint8_t>(s.index()));
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, PlanarSurface>) {
          w.vec(x.origin);
          w.vec(x.normal);
          w.vec(x.u);
          w.vec(x.v);
          w.u64(x.loops.size());
          for (const Polygon2& loop : x.loops) {
            w.u64(loop.size());
            for (const Vec2& p : loop) w.vec2(p);
          }
        } else if constexpr (std::is_same_v<T, CylindricalSurface>) {
          w.vec(x.axis_point);
          w.vec(x.axis);
          w.vec(x.ref);
          w.f64(x.radius);
          w.f64(x.t_min);
          w.f64(x.t_max);
          write_range(w, x.angles);
          w.pod(static_cast<std::uint8_t>(x.convex));
        } else if constexpr (std::is_same_v<T, ConicalSurface>) {
          w.vec(x.apex);
          w.vec(x.axis);
          w.vec(x.ref);
          w.f64(x.half_angle);
          w.f64(x.t_min);
          w.f64(x.t_max);
          write_range(w, x.angles);
          w.pod(static_cast<std::uint8_t>(x.convex));
        } else if constexpr (std::is_same_v<T, SphericalSurface>) {
          w.vec(x.center);
          w.f64(x.radius);
          w.pod(static_cast<std::uint8_t>(x.convex));
          w.pod(static_cast<std::uint8_t>(x.full));
        } else if constexpr (std::is_same_v<T, ToroidalSurface>) {
          w.vec(x.center);
          w.vec(x.axis);
          w.vec(x.ref);
          w.f64(x.major_radius);
          w.f64(x.minor_radius);
          write_range(w, x.angles);
          w.pod(static_cast<std::uint8_t>(x.convex));
        } else {
          static_assert(std::is_same_v<T, FreeformSurface>);
          w.u64(x.vertices.size());
          for (int v : x.vertices) w.pod(static_cast<std::int32_t>(v));
          w.u64(x.normals.size());
          for (const Vec3& n : x.normals) w.vec(n);
        }
      },
      s);
}

Surface read_surface(Reader& r) {
  switch (r.pod<std::uint8_t>()) {
    case 0: {
      PlanarSurface x;
      x.origin = r.vec();
      x.normal = r.vec();
      x.u = r.vec();
      x.v = r.vec();
      x.loops.resize(r.count(8));
      for (Polygon2& loop : x.loops) {
        loop.resize(r.count(16));
        for (Vec2& p : loop) p = r.vec2();
      }
      return x;
    }
    case 1: {
      CylindricalSurface x;
      x.axis_point = r.vec();
      x.axis = r.vec();
      x.ref = r.vec();
      x.radius = r.f64();
      x.t_min = r.f64();
      x.t_max = r.f64();
      x.angles = read_range(r);
      x.convex = r.flag();
      return x;
    }
    case 2: {
      ConicalSurface x;
      x.apex = r.vec();
      x.axis = r.vec();
      x.ref = r.vec();
      x.half_angle = r.f64();
      x.t_min = r.f64();
      x.t_max = r.f64();
      x.angles = read_range(r);
      x.convex = r.flag();
      return x;
    }
    case 3: {
      SphericalSurface x;
      x.center = r.vec();
      x.radius = r.f64();
      x.convex = r.flag();
      x.full = r.flag();
      return x;
    }
    case 4: {
      ToroidalSurface x;
      x.center = r.vec();
      x.axis = r.vec();
      x.ref = r.vec();
      x.major_radius = r.f64();
      x.minor_radius = r.f64();
      x.angles = read_range(r);
      x.convex = r.flag();
      return x;
    }
    case 5: {
      FreeformSurface x;
      x.vertices.resize(r.count(4));
      for (int& v : x.vertices) v = r.index();
      x.normals.resize(r.count(24));
      for (Vec3& n : x.normals) n = r.vec();
      return x;
    }
    default:
      r.bad();
  }
}

void write_part(Writer& w, const Part& p) {
  w.str(p.name);
  w.u64(p.mesh.vertices.size());
  for (const Vec3& v : p.mesh.vertices) w.vec(v);
  w.u64(p.mesh.triangles.size());
  for (const auto& t : p.mesh.triangles)
    for (int k : t) w.pod(static_cast<std::int32_t>(k));
  w.u64(p.faces.size());
  for (const AnalyticFace& f : p.faces) {
    write_surface(w, f.surface);
    w.u64(f.triangles.size());
    for (int t : f.triangles) w.pod(static_cast<std::int32_t>(t));
    w.pod(static_cast<std::uint8_t>(f.from_facets));
    w.f64(f.fit_error);
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) w.f64(p.pose.rotation(i, j));
  w.vec(p.pose.translation);
  w.f64(p.mesh_deflection);
  w.pod(static_cast<std::uint8_t>(p.from_cad));
}

Part read_part(Reader& r) {
  Part p;
  p.name = r.str();
  p.mesh.vertices.resize(r.count(24));
  for (Vec3& v : p.mesh.vertices) v = r.vec();
  p.mesh.triangles.resize(r.count(12));
  const int n = static_cast<int>(p.mesh.vertices.size());
  for (auto& t : p.mesh.triangles)
    for (int& k : t) {
      k = r.index();
      if (k < 0 || k >= n) r.bad();
    }
  p.faces.resize(r.count(1));
  const int triangles = static_cast<int>(p.mesh.triangles.size());
  for (AnalyticFace& f : p.faces) {
    f.surface = read_surface(r);
    f.triangles.resize(r.count(4));
    for (int& t : f.triangles) {
      t = r.index();
      if (t < 0 || t >= triangles) r.bad();
    }
    f.from_facets = r.flag();
    f.fit_error = r.f64();
    if (const auto* ff = std::get_if<FreeformSurface>(&f.surface))
      for (int v : ff->vertices)
        if (v < 0 || v >= n) r.bad();
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) p.pose.rotation(i, j) = r.f64();
  p.pose.translation = r.vec();
  p.mesh_deflection = r.f64();
  p.from_cad = r.flag();
  return p;
}

}  // namespace

std::string serialise(const LoadResult& result) {
  Writer w;
  w.pod(kMagic);
  w.pod(kVersion);
  const Assembly& a = result.assembly;
  w.str(a.name);
  w.str(a.source);
  w.pod(static_cast<std::int8_t>(a.up ? static_cast<int>(*a.up) : -1));
  w.u64(a.parts.size());
  for (const Part& p : a.parts) write_part(w, p);
  w.u64(a.threads.size());
  for (const ThreadDeclaration& t : a.threads) {
    w.vec(t.point);
    w.f64(t.pitch);
    w.pod(static_cast<std::uint8_t>(t.hand));
  }
  w.u64(a.fixed.size());
  for (const FixedPair& f : a.fixed) {
    w.pod(static_cast<std::int32_t>(f.a));
    w.pod(static_cast<std::int32_t>(f.b));
    w.pod(static_cast<std::uint8_t>(f.kind));
  }
  w.u64(result.warnings.size());
  for (const std::string& s : result.warnings) w.str(s);
  return w.take();
}

LoadResult deserialise(std::string_view bytes, const std::string& file) {
  Reader r(bytes, file);
  if (r.pod<std::uint32_t>() != kMagic || r.pod<std::uint32_t>() != kVersion) r.bad();
  LoadResult result;
  Assembly& a = result.assembly;
  a.name = r.str();
  a.source = r.str();
  const int up = r.pod<std::int8_t>();
  if (up > static_cast<int>(UpAxis::minus_z)) r.bad();
  if (up >= 0) a.up = static_cast<UpAxis>(up);
  const std::size_t parts = r.count(8);
  a.parts.reserve(parts);
  for (std::size_t i = 0; i < parts; ++i) a.parts.push_back(read_part(r));
  a.threads.resize(r.count(33));
  for (ThreadDeclaration& t : a.threads) {
    t.point = r.vec();
    t.pitch = r.f64();
    const int hand = r.pod<std::uint8_t>();
    if (hand > 1) r.bad();
    t.hand = static_cast<Hand>(hand);
  }
  a.fixed.resize(r.count(9));
  const int n = static_cast<int>(a.parts.size());
  for (FixedPair& f : a.fixed) {
    f.a = r.index();
    f.b = r.index();
    const int kind = r.pod<std::uint8_t>();
    if (f.a < 0 || f.a >= n || f.b < 0 || f.b >= n || kind > 2) r.bad();
    f.kind = static_cast<FixedKind>(kind);
  }
  result.warnings.resize(r.count(8));
  for (std::string& s : result.warnings) s = r.str();
  if (!r.done()) r.bad();
  return result;
}

}  // namespace grasp::detail
