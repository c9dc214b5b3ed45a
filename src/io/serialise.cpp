#include "io/detail/serialise.h"

#include <array>
#include <concepts>
#include <cstring>
#include <optional>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "grasp/model/error.h"

namespace grasp::detail {
namespace {

constexpr std::uint32_t kMagic = 0x50535247;  // "GRSP"
constexpr std::uint32_t kVersion = 2;

// Each structure's fields are listed once, in `fields`, and the Writer and the Reader walk the
// same list: a field cannot be written and then forgotten when read, or read in another order.
// Scalars are little-endian as the machine holds them (parent and child are the same program);
// bool and the enums take one byte, int four, sizes eight.
template <class X, class T>
concept is = std::same_as<std::remove_const_t<X>, T>;

template <class Io, is<AngularRange> X>
void fields(Io& io, X& x) {
  io(x.start, x.span);
}
template <class Io, is<PlanarSurface> X>
void fields(Io& io, X& x) {
  io(x.origin, x.normal, x.u, x.v, x.loops);
}
template <class Io, is<CylindricalSurface> X>
void fields(Io& io, X& x) {
  io(x.axis_point, x.axis, x.ref, x.radius, x.t_min, x.t_max, x.angles, x.convex);
}
template <class Io, is<ConicalSurface> X>
void fields(Io& io, X& x) {
  io(x.apex, x.axis, x.ref, x.half_angle, x.t_min, x.t_max, x.angles, x.convex);
}
template <class Io, is<SphericalSurface> X>
void fields(Io& io, X& x) {
  io(x.center, x.radius, x.convex, x.full);
}
template <class Io, is<ToroidalSurface> X>
void fields(Io& io, X& x) {
  io(x.center, x.axis, x.ref, x.major_radius, x.minor_radius, x.angles, x.convex);
}
template <class Io, is<FreeformSurface> X>
void fields(Io& io, X& x) {
  io(x.vertices, x.normals);
}
template <class Io, is<AnalyticFace> X>
void fields(Io& io, X& x) {
  io(x.surface, x.triangles, x.from_facets, x.fit_error);
}
template <class Io, is<Part> X>
void fields(Io& io, X& x) {
  io(x.name, x.mesh.vertices, x.mesh.triangles, x.faces, x.pose.rotation, x.pose.translation,
     x.mesh_deflection, x.from_cad);
}
template <class Io, is<ThreadDeclaration> X>
void fields(Io& io, X& x) {
  io(x.point, x.pitch, x.hand);
}
template <class Io, is<FixedPair> X>
void fields(Io& io, X& x) {
  io(x.a, x.b, x.kind);
}
template <class Io, is<LoadResult> X>
void fields(Io& io, X& x) {
  io(x.assembly.name, x.assembly.source, x.assembly.up, x.assembly.parts, x.assembly.threads,
     x.assembly.fixed, x.warnings);
}

// The largest value of each enum written as one byte.
constexpr int enum_max(Hand) { return static_cast<int>(Hand::left); }
constexpr int enum_max(FixedKind) { return static_cast<int>(FixedKind::welded); }
constexpr int enum_max(UpAxis) { return static_cast<int>(UpAxis::minus_z); }

class Writer {
 public:
  template <class... T>
    requires(sizeof...(T) > 1)
  void operator()(const T&... v) {
    ((*this)(v), ...);
  }
  void operator()(double v) { put(v); }
  void operator()(bool v) { put(static_cast<std::uint8_t>(v)); }
  void operator()(int v) { put(static_cast<std::int32_t>(v)); }
  template <class E>
    requires std::is_enum_v<E>
  void operator()(E v) {
    put(static_cast<std::uint8_t>(v));
  }
  void operator()(const std::optional<UpAxis>& up) {
    put(static_cast<std::int8_t>(up ? static_cast<int>(*up) : -1));
  }
  void operator()(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    out_ += s;
  }
  void operator()(const Vec3& v) { (*this)(v[0], v[1], v[2]); }
  void operator()(const Vec2& v) { (*this)(v[0], v[1]); }
  void operator()(const Mat3& m) {
    for (int i = 0; i < 3; ++i) (*this)(m(i, 0), m(i, 1), m(i, 2));
  }
  template <class T, std::size_t N>
  void operator()(const std::array<T, N>& a) {
    for (const T& x : a) (*this)(x);
  }
  template <class T>
  void operator()(const std::vector<T>& v) {
    put(static_cast<std::uint64_t>(v.size()));
    for (const T& x : v) (*this)(x);
  }
  void operator()(const Surface& s) {
    put(static_cast<std::uint8_t>(s.index()));
    std::visit([&](const auto& x) { fields(*this, x); }, s);
  }
  template <class T>
    requires std::is_class_v<T>
  void operator()(const T& x) {
    fields(*this, x);
  }
  std::string take() { return std::move(out_); }

 private:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  std::string out_;
};

template <class T>
struct is_vector : std::false_type {};
template <class T>
struct is_vector<std::vector<T>> : std::true_type {};

// The fewest bytes one written T takes: a bound on how many items a count can claim, and so on
// what a damaged count can make the reader allocate (at most a few times the message's size).
template <class T>
constexpr std::size_t min_bytes() {
  if constexpr (std::is_same_v<T, double>) return 8;
  if constexpr (std::is_same_v<T, int>) return 4;
  if constexpr (std::is_same_v<T, Vec3>) return 24;
  if constexpr (std::is_same_v<T, Vec2>) return 16;
  if constexpr (std::is_same_v<T, std::array<int, 3>>) return 12;
  if constexpr (std::is_same_v<T, std::string> || is_vector<T>::value) return 8;
  // surface tag, triangles, from_facets, fit_error
  if constexpr (std::is_same_v<T, AnalyticFace>) return 1 + 8 + 1 + 8;
  // name, vertices, triangles, faces, rotation, translation, deflection, from_cad
  if constexpr (std::is_same_v<T, Part>) return 8 + 8 + 8 + 8 + 72 + 24 + 8 + 1;
  if constexpr (std::is_same_v<T, ThreadDeclaration>) return 24 + 8 + 1;
  if constexpr (std::is_same_v<T, FixedPair>) return 4 + 4 + 1;
  return 1;
}

class Reader {
 public:
  Reader(std::string_view bytes, const std::string& file) : in_(bytes), file_(file) {}

  template <class... T>
    requires(sizeof...(T) > 1)
  void operator()(T&... v) {
    ((*this)(v), ...);
  }
  void operator()(double& v) { v = get<double>(); }
  void operator()(bool& v) { v = get<std::uint8_t>() != 0; }
  void operator()(int& v) { v = get<std::int32_t>(); }
  template <class E>
    requires std::is_enum_v<E>
  void operator()(E& v) {
    const int k = get<std::uint8_t>();
    if (k > enum_max(E{})) bad();
    v = static_cast<E>(k);
  }
  void operator()(std::optional<UpAxis>& up) {
    const int k = get<std::int8_t>();
    if (k < -1 || k > enum_max(UpAxis{})) bad();
    up = k < 0 ? std::nullopt : std::optional<UpAxis>(static_cast<UpAxis>(k));
  }
  void operator()(std::string& s) {
    const std::size_t n = count(1);
    s.assign(in_.substr(at_, n));
    at_ += n;
  }
  void operator()(Vec3& v) { (*this)(v[0], v[1], v[2]); }
  void operator()(Vec2& v) { (*this)(v[0], v[1]); }
  void operator()(Mat3& m) {
    for (int i = 0; i < 3; ++i) (*this)(m(i, 0), m(i, 1), m(i, 2));
  }
  template <class T, std::size_t N>
  void operator()(std::array<T, N>& a) {
    for (T& x : a) (*this)(x);
  }
  template <class T>
  void operator()(std::vector<T>& v) {
    v.resize(count(min_bytes<T>()));
    for (T& x : v) (*this)(x);
  }
  void operator()(Surface& s) {
    const std::size_t k = get<std::uint8_t>();
    if (k >= std::variant_size_v<Surface>) bad();
    read_alternative(s, k, std::make_index_sequence<std::variant_size_v<Surface>>());
  }
  template <class T>
    requires std::is_class_v<T>
  void operator()(T& x) {
    fields(*this, x);
  }

  [[nodiscard]] std::uint32_t word() { return get<std::uint32_t>(); }
  [[nodiscard]] bool done() const { return at_ == in_.size(); }
  [[noreturn]] void bad() const {
    throw Error(file_, "the isolated reader's answer is damaged (at byte " + std::to_string(at_) +
                           " of " + std::to_string(in_.size()) + ")");
  }

 private:
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    if (in_.size() - at_ < sizeof(T)) bad();
    T v;
    std::memcpy(&v, in_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  // A count of items of at least `item_bytes` each: never more than the bytes left allow.
  std::size_t count(std::size_t item_bytes) {
    const std::uint64_t n = get<std::uint64_t>();
    if (n > (in_.size() - at_) / item_bytes) bad();
    return static_cast<std::size_t>(n);
  }
  template <std::size_t... I>
  void read_alternative(Surface& s, std::size_t k, std::index_sequence<I...>) {
    (void)((k == I ? (fields(*this, s.emplace<I>()), true) : false) || ...);
  }

  std::string_view in_;
  std::size_t at_ = 0;
  const std::string& file_;
};

// Indices that must name something: a triangle's vertices, a face's triangles and a freeform
// face's vertices within their part, a fixed pair's parts within the assembly.
bool indices_valid(const LoadResult& r) {
  const auto within = [](int i, std::size_t n) { return i >= 0 && static_cast<std::size_t>(i) < n; };
  for (const Part& p : r.assembly.parts) {
    for (const auto& t : p.mesh.triangles)
      for (int k : t)
        if (!within(k, p.mesh.vertices.size())) return false;
    for (const AnalyticFace& f : p.faces) {
      for (int t : f.triangles)
        if (!within(t, p.mesh.triangles.size())) return false;
      if (const auto* ff = std::get_if<FreeformSurface>(&f.surface)) {
        for (int v : ff->vertices)
          if (!within(v, p.mesh.vertices.size())) return false;
      }
    }
  }
  for (const FixedPair& f : r.assembly.fixed)
    if (!within(f.a, r.assembly.parts.size()) || !within(f.b, r.assembly.parts.size())) return false;
  return true;
}

}  // namespace

std::string serialise(const LoadResult& result) {
  Writer w;
  w(static_cast<int>(kMagic), static_cast<int>(kVersion));
  w(result);
  return w.take();
}

LoadResult deserialise(std::string_view bytes, const std::string& file) {
  Reader r(bytes, file);
  if (r.word() != kMagic || r.word() != kVersion) r.bad();
  LoadResult result;
  r(result);
  if (!r.done() || !indices_valid(result)) r.bad();
  return result;
}

}  // namespace grasp::detail
