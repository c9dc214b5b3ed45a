// Pieces, their pairs' regions and the queries of the extended NDBG (docs/extended.md); the
// exact arrangement itself is detail::SphereArrangement.
#include "grasp/extended/extended_ndbg.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <unordered_map>

#include "extended/detail/sphere_arrangement.h"
#include "grasp/model/error.h"

namespace grasp {
namespace {

// Appends `d` (normalised) unless it or its opposite is there already (to round-off only: the
// directions are candidates of a test whose answer is checked exactly, so merging is for speed).
void add_direction(std::vector<Vec3>& out, const Vec3& d) {
  const double n = d.norm();
  if (!(n > 0) || !std::isfinite(n)) return;
  const Vec3 u = d / n;
  for (const Vec3& o : out)
    if (std::abs(std::abs(o.dot(u)) - 1.0) < 1e-15) return;
  out.push_back(u);
}

// A direction h with h·(q − p) > 0 for every vertex p of P and q of Q, by the separating-axis
// theorem for convex polytopes (a face normal of either, or a cross product of an edge of each),
// the candidate with the widest gap; none when the pieces meet.
std::optional<Vec3> separating_axis(const ConvexPiece& p, const ConvexPiece& q) {
  std::optional<Vec3> best;
  double best_gap = 0.0;
  auto try_axis = [&](const Vec3& a) {
    double p_lo = std::numeric_limits<double>::infinity(), p_hi = -p_lo;
    double q_lo = p_lo, q_hi = -p_lo;
    for (const Vec3& v : p.vertices) {
      const double t = a.dot(v);
      p_lo = std::min(p_lo, t);
      p_hi = std::max(p_hi, t);
    }
    for (const Vec3& v : q.vertices) {
      const double t = a.dot(v);
      q_lo = std::min(q_lo, t);
      q_hi = std::max(q_hi, t);
    }
    if (q_lo - p_hi > best_gap) {
      best_gap = q_lo - p_hi;
      best = a;
    }
    if (p_lo - q_hi > best_gap) {
      best_gap = p_lo - q_hi;
      best = Vec3(-a);
    }
  };
  for (const Vec3& n : p.normals) try_axis(n);
  for (const Vec3& n : q.normals) try_axis(n);
  for (const Vec3& e : p.edges) {
    for (const Vec3& f : q.edges) {
      const Vec3 c = e.cross(f);
      const double n = c.norm();
      if (n > 1e-12) try_axis(c / n);
    }
  }
  return best;
}

// The pieces with every vertex coordinate rounded to a multiple of 2^(e − 31), 2^e the least
// power of two at or above the largest magnitude: integers below 2^31 in that unit, whose
// differences, and those times the arrangement's small integer rotation, are exact in doubles.
// A vertex moves by at most 2^−32 of the largest coordinate.
std::vector<ConvexPiece> snapped(std::vector<ConvexPiece> pieces) {
  double largest = 0.0;
  for (const ConvexPiece& p : pieces)
    for (const Vec3& v : p.vertices) largest = std::max(largest, v.cwiseAbs().maxCoeff());
  if (!(largest > 0) || !std::isfinite(largest)) return pieces;
  int e = 0;
  std::frexp(largest, &e);  // largest < 2^e
  const double unit = std::ldexp(1.0, e - 31);
  for (ConvexPiece& p : pieces)
    for (Vec3& v : p.vertices)
      for (int c = 0; c < 3; ++c) v[c] = std::nearbyint(v[c] / unit) * unit;
  return pieces;
}

}  // namespace

ConvexPiece triangle_piece(int part, const Vec3& a, const Vec3& b, const Vec3& c) {
  ConvexPiece piece;
  piece.part = part;
  piece.vertices = {a, b, c};
  add_direction(piece.normals, (b - a).cross(c - a));
  add_direction(piece.edges, b - a);
  add_direction(piece.edges, c - b);
  add_direction(piece.edges, a - c);
  return piece;
}

ConvexPiece convex_piece(int part, const TriangleMesh& mesh) {
  ConvexPiece piece;
  piece.part = part;
  std::vector<char> used(mesh.vertices.size(), 0);
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) used[static_cast<std::size_t>(t[k])] = 1;
    const Vec3 a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Vec3 b = mesh.vertices[static_cast<std::size_t>(t[1])];
    const Vec3 c = mesh.vertices[static_cast<std::size_t>(t[2])];
    add_direction(piece.normals, (b - a).cross(c - a));
    add_direction(piece.edges, b - a);
    add_direction(piece.edges, c - b);
    add_direction(piece.edges, a - c);
  }
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    if (used[i]) piece.vertices.push_back(mesh.vertices[i]);
  return piece;
}

std::vector<ConvexPiece> erode(const ConvexPiece& piece, double e, const Vec3& outward) {
  if (!(e > 0)) return {piece};
  ConvexPiece out = piece;
  if (piece.vertices.size() == 3 && piece.normals.size() <= 1) {
    const Vec3 &a = piece.vertices[0], &b = piece.vertices[1], &c = piece.vertices[2];
    const double la = (c - b).norm(), lb = (a - c).norm(), lc = (b - a).norm();
    const double perimeter = la + lb + lc;
    const double area = 0.5 * (b - a).cross(c - a).norm();
    if (!(perimeter > 0) || !(area > 0)) return {};
    const double r = 2.0 * area / perimeter;
    if (r <= e) return {};
    const Vec3 incentre = (la * a + lb * b + lc * c) / perimeter;
    const double s = (r - e) / r;
    Vec3 shift = Vec3::Zero();
    if (outward.norm() > 0) shift = -e * outward.normalized();
    for (Vec3& v : out.vertices) v = incentre + s * (v - incentre) + shift;
    return {out};
  }
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& v : piece.vertices) centroid += v;
  centroid /= static_cast<double>(piece.vertices.size());
  double least = std::numeric_limits<double>::infinity();
  for (const Vec3& n : piece.normals) {
    double hi = -std::numeric_limits<double>::infinity();
    for (const Vec3& v : piece.vertices) hi = std::max(hi, n.dot(v - centroid));
    double lo = std::numeric_limits<double>::infinity();
    for (const Vec3& v : piece.vertices) lo = std::min(lo, n.dot(v - centroid));
    least = std::min({least, hi, -lo});  // each normal line bounds the piece on both sides
  }
  if (!(least > e)) return {};
  const double s = 1.0 - e / least;
  for (Vec3& v : out.vertices) v = centroid + s * (v - centroid);
  return {out};
}

ExtendedNdbg::ExtendedNdbg(int parts, const std::vector<ConvexPiece>& given,
                           const std::vector<DirectionalConstraint>& contacts)
    : parts_(parts) {
  const std::vector<ConvexPiece> pieces = snapped(given);
  const auto start = std::chrono::steady_clock::now();
  if (parts < 0) throw Error("extended NDBG: a negative part count");
  arc_of_.assign(static_cast<std::size_t>(parts),
                 std::vector<int>(static_cast<std::size_t>(parts), -1));
  auto arc = [&](int i, int j) {
    int& id = arc_of_[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
    if (id < 0) {
      id = static_cast<int>(arcs_.size());
      arcs_.emplace_back(i, j);
      regions_of_.emplace_back();
    }
    return id;
  };
  for (const ConvexPiece& p : pieces)
    if (p.part < 0 || p.part >= parts || p.vertices.empty())
      throw Error("extended NDBG: a piece of part " + std::to_string(p.part) + " of " +
                  std::to_string(parts) + " parts, or without vertices");
  std::vector<detail::SphereRegion> regions;
  auto add = [&](detail::SphereRegion r) {
    regions_of_[static_cast<std::size_t>(r.arc)].push_back(static_cast<int>(regions.size()));
    regions.push_back(std::move(r));
  };
  for (std::size_t a = 0; a < pieces.size(); ++a) {
    for (std::size_t b = a + 1; b < pieces.size(); ++b) {
      const ConvexPiece& p = pieces[a];
      const ConvexPiece& q = pieces[b];
      if (p.part == q.part) continue;
      ++stats_.piece_pairs;
      const std::optional<Vec3> h = separating_axis(p, q);
      for (int side = 0; side < 2; ++side) {
        // side 0: p's part moving into q's (C = q ⊖ p); side 1 the reverse.
        const ConvexPiece& moving = side == 0 ? p : q;
        const ConvexPiece& still = side == 0 ? q : p;
        detail::SphereRegion r;
        r.arc = arc(moving.part, still.part);
        if (!h) {
          r.kind = detail::SphereRegion::Kind::whole;
        } else {
          r.kind = detail::SphereRegion::Kind::cone;
          r.axis = side == 0 ? *h : Vec3(-*h);
          r.heads.reserve(moving.vertices.size() * still.vertices.size());
          for (const Vec3& s : still.vertices) {
            for (const Vec3& m : moving.vertices) {
              r.heads.push_back(s);
              r.tails.push_back(m);
            }
          }
        }
        add(std::move(r));
      }
    }
  }
  for (const DirectionalConstraint& c : contacts) {
    if (c.moving < 0 || c.moving >= parts || c.still < 0 || c.still >= parts || c.moving == c.still)
      throw Error("extended NDBG: a contact constraint between parts " + std::to_string(c.moving) +
                  " and " + std::to_string(c.still));
    detail::SphereRegion r;
    r.kind = detail::SphereRegion::Kind::half;
    r.arc = arc(c.moving, c.still);
    r.normal = c.normal;
    add(std::move(r));
    ++stats_.contact_regions;
  }
  stats_.pieces = static_cast<std::int64_t>(pieces.size());
  sphere_ = std::make_unique<detail::SphereArrangement>(regions);
  const detail::SphereStats& s = sphere_->stats();
  stats_.regions = s.regions;
  stats_.whole_regions = s.wholes;
  stats_.flat_regions = s.flat;
  stats_.boundary_arcs = s.boundary_arcs;
  stats_.vertices = s.vertices;
  stats_.edges = s.edges;
  stats_.faces = s.faces;
  stats_.build_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

ExtendedNdbg::~ExtendedNdbg() = default;
ExtendedNdbg::ExtendedNdbg(ExtendedNdbg&&) noexcept = default;
ExtendedNdbg& ExtendedNdbg::operator=(ExtendedNdbg&&) noexcept = default;

int ExtendedNdbg::arc_id(int i, int j) const {
  if (i < 0 || j < 0 || i >= parts_ || j >= parts_) return -1;
  return arc_of_[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
}

bool ExtendedNdbg::traverse(
    const std::function<bool(const ExtendedCell&, const BlockingGraph&)>& visit, bool boundaries) {
  BlockingGraph g(parts_, arcs_);
  sphere_->set_boundaries(boundaries);
  const bool done =
      sphere_->traverse(g, [&](const detail::SphereCell& c, const BlockingGraph& dbg) {
        ExtendedCell cell;
        cell.kind = c.kind == detail::SphereCellKind::vertex ? NdbgCellKind::vertex
                    : c.kind == detail::SphereCellKind::edge ? NdbgCellKind::edge
                                                             : NdbgCellKind::face;
        cell.direction = c.direction;
        cell.edge_point = c.edge_point;
        cell.inward = c.inward;
        cell.from = c.from;
        cell.to = c.to;
        cell.normal = c.normal;
        cell.boundary = c.boundary;
        cell.id = c.id;
        cell.left = c.left;
        cell.right = c.right;
        cell.from_id = c.from_id;
        cell.to_id = c.to_id;
        return visit(cell, dbg);
      });
  stats_.crossings = sphere_->stats().crossings;
  return done;
}

std::vector<std::vector<int>> ExtendedNdbg::weights_at(const std::vector<Vec3>& directions) {
  BlockingGraph g(parts_, arcs_);
  auto w = sphere_->weights_at(g, directions);
  stats_.crossings = sphere_->stats().crossings;
  return w;
}

std::vector<int> ExtendedNdbg::weights_by_membership(const Vec3& d) const {
  std::vector<int> w(arcs_.size(), 0);
  for (std::size_t a = 0; a < arcs_.size(); ++a)
    for (const int r : regions_of_[a])
      if (sphere_->contains(r, d)) ++w[a];
  return w;
}

bool ExtendedNdbg::separates(const PartSet& moving, const Vec3& d) const {
  for (std::size_t a = 0; a < arcs_.size(); ++a) {
    const auto [i, j] = arcs_[a];
    if (!moving.contains(i) || moving.contains(j)) continue;
    for (const int r : regions_of_[a])
      if (sphere_->contains(r, d)) return false;
  }
  return true;
}

std::optional<Vec3> ExtendedNdbg::certified_direction(const ExtendedCell& cell,
                                                      const PartSet& moving) const {
  if (separates(moving, cell.direction)) return cell.direction;
  if (cell.kind != NdbgCellKind::face) {
    const Vec3& d = cell.direction;
    const double big = d.cwiseAbs().maxCoeff();
    for (int k = 1; k <= 24; ++k) {
      const Vec3 r((d / big * k).array().round());
      if (r.norm() > 0 && (r.normalized() - d).norm() < 1e-6 && separates(moving, r))
        return r.normalized();
    }
    return std::nullopt;
  }
  for (double eps = 1e-1; eps >= 1e-13; eps *= 0.1) {
    const Vec3 d = (cell.edge_point + eps * cell.inward).normalized();
    if (separates(moving, d)) return d;
  }
  return std::nullopt;
}

std::vector<ExtendedCell> ExtendedNdbg::separating_cells(const PartSet& moving) {
  std::vector<int> leaving;  // the arcs from `moving` to the others
  for (std::size_t a = 0; a < arcs_.size(); ++a)
    if (moving.contains(arcs_[a].first) && !moving.contains(arcs_[a].second))
      leaving.push_back(static_cast<int>(a));
  std::vector<ExtendedCell> out;
  traverse(
      [&](const ExtendedCell& cell, const BlockingGraph& g) {
        for (const int a : leaving)
          if (g.present(a)) return true;
        out.push_back(cell);
        return true;
      },
      true);
  return out;
}

std::vector<SeparatingRegion> ExtendedNdbg::separating_regions(const PartSet& moving) {
  std::vector<int> leaving;
  for (std::size_t a = 0; a < arcs_.size(); ++a)
    if (moving.contains(arcs_[a].first) && !moving.contains(arcs_[a].second))
      leaving.push_back(static_cast<int>(a));
  // Every cell's freedom, the free ones kept; edges keep their incidences.
  std::unordered_map<std::uintptr_t, bool> free_of;
  std::vector<ExtendedCell> cells;
  traverse([&](const ExtendedCell& cell, const BlockingGraph& g) {
    bool free = true;
    for (const int a : leaving)
      if (g.present(a)) {
        free = false;
        break;
      }
    free_of[cell.id] = free;
    if (free || cell.kind == NdbgCellKind::edge) cells.push_back(cell);
    return true;
  });
  // Union-find over the free cells.
  std::unordered_map<std::uintptr_t, std::uintptr_t> parent;
  std::function<std::uintptr_t(std::uintptr_t)> find = [&](std::uintptr_t x) {
    std::uintptr_t r = x;
    while (parent[r] != r) r = parent[r];
    while (parent[x] != r) {
      const std::uintptr_t next = parent[x];
      parent[x] = r;
      x = next;
    }
    return r;
  };
  auto unite = [&](std::uintptr_t a, std::uintptr_t b) { parent[find(a)] = find(b); };
  for (const ExtendedCell& c : cells)
    if (free_of[c.id]) parent.emplace(c.id, c.id);
  for (const ExtendedCell& c : cells) {
    if (c.kind != NdbgCellKind::edge || !free_of[c.id]) continue;
    for (const std::uintptr_t other : {c.left, c.right, c.from_id, c.to_id})
      if (free_of.count(other) && free_of[other]) unite(c.id, other);
  }
  std::map<std::uintptr_t, std::size_t> index;
  std::vector<SeparatingRegion> out;
  std::vector<const ExtendedCell*> best;  // per region, the cell its direction comes from
  for (const ExtendedCell& c : cells) {
    if (!free_of[c.id]) continue;
    const std::uintptr_t root = find(c.id);
    auto [it, fresh] = index.try_emplace(root, out.size());
    if (fresh) {
      out.emplace_back();
      out.back().dimension = 0;
      best.push_back(&c);
    }
    SeparatingRegion& r = out[it->second];
    const int dim = c.kind == NdbgCellKind::face ? 2 : c.kind == NdbgCellKind::edge ? 1 : 0;
    (dim == 2 ? r.faces : dim == 1 ? r.edges : r.vertices) += 1;
    if (dim > r.dimension) {
      r.dimension = dim;
      best[it->second] = &c;
    }
  }
  // Boundary arcs: edges between a free face and a blocked one.
  for (const ExtendedCell& c : cells) {
    if (c.kind != NdbgCellKind::edge) continue;
    const bool l = free_of.count(c.left) && free_of[c.left];
    const bool r = free_of.count(c.right) && free_of[c.right];
    if (l == r) continue;
    const std::uintptr_t face = l ? c.left : c.right;
    SeparatingRegion& region = out[index[find(face)]];
    // Oriented with the region on the left.
    region.boundary.push_back(
        {l ? c.from : c.to, l ? c.to : c.from, l ? c.normal : Vec3(-c.normal), free_of[c.id]});
  }
  // A region's direction: the first of the lattice directions with coordinates in {−1, 0, 1}
  // (the axes first) that lies in it, else one from the cell of its highest dimension.
  std::vector<Vec3> nice = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z)
        if (std::abs(x) + std::abs(y) + std::abs(z) >= 2) nice.emplace_back(x, y, z);
  std::vector<char> chosen(out.size(), 0);
  // Whether the directions around d (turned by 1e-6 four ways) are free too: d inside the
  // region rather than on its boundary, the better example (the check of d itself is exact).
  auto inside = [&](const Vec3& d) {
    const Vec3 u = d.unitOrthogonal(), v = d.normalized().cross(u);
    for (const Vec3& t : {u, Vec3(-u), v, Vec3(-v)})
      if (!separates(moving, (d.normalized() + 1e-6 * t).normalized())) return false;
    return true;
  };
  if (out.size() == 1) {
    // One region holds every free direction: the first free candidate inside it, else on its
    // boundary.
    for (int pass = 0; pass < 2 && !chosen[0]; ++pass)
      for (const Vec3& d : nice)
        if (separates(moving, d) && (pass == 1 || inside(d))) {
          out[0].direction = d.normalized();
          out[0].checked = true;
          chosen[0] = 1;
          break;
        }
  } else if (out.size() > 1) {
    // Several: which one holds a candidate takes a point location (O(arrangement) each).
    const auto where = sphere_->locate_cells(nice);
    for (int dim = 2; dim >= 0; --dim) {
      for (std::size_t q = 0; q < nice.size(); ++q) {
        const detail::SphereCellKind kind = where[q].first;
        if ((dim == 2) != (kind == detail::SphereCellKind::face) ||
            (dim == 1) != (kind == detail::SphereCellKind::edge))
          continue;
        const std::uintptr_t id = where[q].second;
        if (!free_of.count(id) || !free_of[id]) continue;
        const std::size_t k = index[find(id)];
        if (chosen[k] || !separates(moving, nice[q])) continue;
        out[k].direction = nice[q].normalized();
        out[k].checked = true;
        chosen[k] = 1;
      }
    }
  }
  for (std::size_t k = 0; k < out.size(); ++k) {
    if (chosen[k]) continue;
    const std::optional<Vec3> d = certified_direction(*best[k], moving);
    out[k].direction = d ? *d : best[k]->direction;
    out[k].checked = d.has_value();
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const SeparatingRegion& a, const SeparatingRegion& b) {
                     if (a.dimension != b.dimension) return a.dimension > b.dimension;
                     return a.faces + a.edges + a.vertices > b.faces + b.edges + b.vertices;
                   });
  return out;
}

std::vector<RemovableSet> ExtendedNdbg::removable_sets(const std::vector<PartSet>* neighbours) {
  std::map<PartSet, RemovableSet> found;
  traverse([&](const ExtendedCell& cell, const BlockingGraph& g) {
    const ReducedGraph r = reduce(g);
    auto take = [&](const PartSet& s) {
      auto [it, fresh] = found.try_emplace(s);
      RemovableSet& out = it->second;
      if (!fresh && out.certified) return;
      const std::optional<Vec3> d = certified_direction(cell, s);
      if (fresh || d) {
        out.moving = s;
        out.direction = d ? *d : cell.direction;
        out.certified = d.has_value();
        out.cell = cell.kind;
      }
    };
    if (neighbours != nullptr)
      conn_subassemblies(r, *neighbours, take);
    else
      all_subassemblies(r, take);
    return true;
  });
  std::vector<RemovableSet> out;
  out.reserve(found.size());
  for (auto& [set, r] : found) out.push_back(std::move(r));
  return out;
}

}  // namespace grasp
