// The linear method: DECOMPOSE of fig. 6.1 with the MOVABLE of figs. 6.2–6.4.
#include "grasp/plan/linear.h"

#include <cmath>
#include <utility>

#include "grasp/contact/connection_graph.h"
#include "grasp/model/error.h"
#include "grasp/motion/local_freedom.h"

namespace grasp {

LinearStats& LinearStats::operator+=(const LinearStats& o) {
  movable_calls += o.movable_calls;
  geometric_calls += o.geometric_calls;
  pe_evaluations += o.pe_evaluations;
  pe_hits += o.pe_hits;
  pe_created += o.pe_created;
  root_sweeps += o.root_sweeps;
  return *this;
}

namespace {

// a − b, counter by counter.
LinearStats difference(const LinearStats& a, const LinearStats& b) {
  LinearStats d;
  d.movable_calls = a.movable_calls - b.movable_calls;
  d.geometric_calls = a.geometric_calls - b.geometric_calls;
  d.pe_evaluations = a.pe_evaluations - b.pe_evaluations;
  d.pe_hits = a.pe_hits - b.pe_hits;
  d.pe_created = a.pe_created - b.pe_created;
  d.root_sweeps = a.root_sweeps - b.root_sweeps;
  return d;
}

}  // namespace

bool connected_within(const std::vector<PartSet>& neighbours, const PartSet& s) {
  const int start = s.first();
  if (start < 0) return false;
  PartSet seen(s.universe());
  seen.insert(start);
  PartSet frontier = seen;
  while (!frontier.empty()) {
    PartSet next(s.universe());
    frontier.for_each([&](int i) { next |= neighbours[i]; });
    next &= s;
    next -= seen;
    seen |= next;
    frontier = std::move(next);
  }
  return seen == s;
}

namespace {

bool sweepable(const Motion& m) {
  return m.type == MotionType::translation || m.type == MotionType::twist;
}

// The parts other than `part` named in blocking pairs.
void add_blockers(const std::vector<BlockingPair>& pairs, int part, PartSet& out) {
  for (const BlockingPair& b : pairs) {
    if (b.moving != part) out.insert(b.moving);
    if (b.still != part) out.insert(b.still);
  }
}

}  // namespace

LinearDecomposer::LinearDecomposer(PlanningContext& context)
    : Decomposer(context), global_(static_cast<std::size_t>(context.part_count())) {
  for (int i = 0; i < context.part_count(); ++i) neighbours_.push_back(context.neighbours(i));
  // GeometricSeparability's choice of the moving side, as sets: the parts that would stay put
  // rather than p — larger by volume, or as large with a lower index.
  const int n = context.part_count();
  if (!context.has_geometry()) return;
  std::vector<double> volume;
  for (const Part& p : context.assembly().parts) volume.push_back(std::abs(p.mesh.volume()));
  beats_.assign(static_cast<std::size_t>(n), PartSet(n));
  for (int p = 0; p < n; ++p)
    for (int q = 0; q < n; ++q)
      if (q != p && (volume[q] > volume[p] || (volume[q] == volume[p] && q < p)))
        beats_[p].insert(q);
}

PartSet LinearDecomposer::blockers_in_root(int part, const Motion& m, bool part_moves) {
  PlanningContext& ctx = context();
  const int n = ctx.part_count();
  PartSet p(n);
  p.insert(part);
  const PartSet rest = p.complement();
  ++stats_.root_sweeps;
  const SweepResult r =
      part_moves ? ctx.sweeper().valid_motion(p, rest, m) : ctx.sweeper().valid_motion(rest, p, m);
  PartSet out(n);
  add_blockers(r.blocking, part, out);
  return out;
}

std::shared_ptr<const PrecedenceExpression> LinearDecomposer::expression_from(int part,
                                                                              const PartSet& node,
                                                                              const Separation& s) {
  PlanningContext& ctx = context();
  const LinearOptions& lo = ctx.request().linear;
  const int n = ctx.part_count();
  const bool global = lo.scope == PeScope::global;
  const bool part_moves = s.moving == MovingSide::first;
  auto e = std::make_shared<PrecedenceExpression>(part, n);
  PartSet rest = node;
  rest.erase(part);
  const Assembly& a = ctx.assembly();

  // A declared fixed partner present decides it before any geometry, in any subassembly.
  if (!s.separable && s.stage == SeparationStage::fixed_pair) {
    if (lo.pe == PeKind::simple) return nullptr;
    PartSet partners(n);
    for (const FixedPair& f : a.fixed) {
      if (f.a == part) partners.insert(f.b);
      if (f.b == part) partners.insert(f.a);
    }
    e->add_blocking_clause(std::move(partners));
    return e;
  }

  // What SEPARABLE({p}, S' ∖ {p}) does in another subassembly S' depends on S' through p's
  // neighbours there (the contacts, hence the cone, the useful motions, the screws) and on
  // which side moves (the one without the largest part): every condition below asks for the
  // same neighbours and the same moving side, so that a reused answer is the one SEPARABLE
  // would give (docs/planning.md, "Precedence expressions").
  const PartSet& neighbours = ctx.neighbours(part);
  PartSet touching = neighbours;
  touching &= node;
  PartSet elsewhere = neighbours;  // neighbours outside S: absent in every subset of S
  elsewhere -= node;
  const PartSet& beats = beats_[part];  // the parts that would stay put instead of p
  const auto same_mover = [&](PrecedenceExpression::Sufficient& t) {
    if (part_moves)
      t.one_of = beats;
    else
      t.absent |= beats;
  };

  if (s.separable) {
    // Simple (all kinds): movable here, so movable in a subset with the same neighbours (6.3);
    // globally, wherever none of the motion's blockers in the root is present (6.8).
    PrecedenceExpression::Sufficient t{PartSet(n), s.motion, part_moves, touching, PartSet(n)};
    if (global) {
      if (sweepable(s.motion)) {
        t.absent = blockers_in_root(part, s.motion, part_moves);
        t.absent |= elsewhere;
      } else {
        t.absent = node.complement();  // any subset of this node
      }
    }
    same_mover(t);
    e->add_sufficient(std::move(t));
    return e;
  }
  if (lo.pe == PeKind::simple) return nullptr;  // ?: nothing learned

  // What a path planner's "no" rested on (thesis §6.3.2, Tables 6.6–6.7): with a Constrained
  // answer, its parts on the other side than p (p cannot leave while they are all there);
  // after a plain "not movable" (or no answer), all of the rest — the superset rule of
  // Bourjault and Baldwin.
  PartSet planner(n);
  if (s.constrained_first.universe() == n) {
    planner = s.constrained_first.contains(part) ? s.constrained_second : s.constrained_first;
    planner &= rest;
  } else if (s.stage == SeparationStage::constrained ||
             (s.stage == SeparationStage::path_planner && ctx.path_planner() != nullptr)) {
    planner = rest;
  }
  PartSet swept(n);
  for (const MotionTrial& t : s.trials) add_blockers(t.blocking, part, swept);

  if (lo.pe == PeKind::contact) {
    PartSet c = touching;
    c |= swept;
    c |= planner;
    c.for_each([&](int q) { e->add_blocking_clause(PartSet::of(n, {q})); });
  } else {
    // Descriptive: the parts touching p grouped by the contact normal they contribute (within
    // the angular tolerance). One present part per group keeps every half-space of the cone.
    // Where the motions tried depend on more than the normals — twists in the rigid model, the
    // screws of a threaded contact — every neighbour is its own group.
    const ConnectionGraph& g = ctx.graph();
    const MotionModel model = ctx.request().separable.motions;
    PartSet single(n);
    single.insert(part);
    bool per_part = model == MotionModel::rigid;
    if (model == MotionModel::hybrid) {
      for (const BoundaryContact& b : boundary_contacts(g, single, touching))
        if (b.contact->type == ContactType::threaded) per_part = true;
    }
    if (per_part) {
      touching.for_each([&](int q) { e->add_blocking_clause(PartSet::of(n, {q})); });
    } else {
      const double cos_tol = std::cos(ctx.freedom().angular_tolerance);
      std::vector<Vec3> normals;
      std::vector<PartSet> groups;
      for (const PointPlaneConstraint& c : boundary_constraints(g, single, touching)) {
        const double len = c.normal.norm();
        if (len <= 0.0) continue;
        const Vec3 u = c.normal / len;
        std::size_t k = 0;
        while (k < normals.size() && normals[k].dot(u) < cos_tol) ++k;
        if (k == normals.size()) {
          normals.push_back(u);
          groups.emplace_back(n);
        }
        groups[k].insert(c.moving == part ? c.still : c.moving);
      }
      // (A neighbour without constraints — a clearance link — adds neither half-spaces nor
      // hull edges, so its absence changes nothing.)
      for (PartSet& grp : groups) e->add_blocking_clause(std::move(grp));
    }
    planner.for_each([&](int q) { e->add_blocking_clause(PartSet::of(n, {q})); });
    // Every motion swept stays blocked while one of its blockers is present (6.5: with fewer
    // neighbours SEPARABLE may try fewer motions, never one it did not try here); and T once
    // every blocker of one of them is gone, the neighbours being the same, so that the motion is
    // tried (6.6 / 6.12).
    for (const MotionTrial& t : s.trials) {
      PartSet blockers(n);
      add_blockers(t.blocking, part, blockers);
      if (blockers.empty()) {
        // Free but not separating (a rotation without an exit): that answer depends on every
        // part, so the rest must all be there.
        rest.for_each([&](int q) { e->add_blocking_clause(PartSet::of(n, {q})); });
        continue;
      }
      if (global && sweepable(t.motion)) blockers = blockers_in_root(part, t.motion, part_moves);
      e->add_blocking_clause(blockers);
      if (!sweepable(t.motion)) continue;
      PrecedenceExpression::Sufficient term{PartSet(n), t.motion, part_moves, touching, PartSet(n)};
      term.absent = std::move(blockers);
      if (global) term.absent |= elsewhere;
      same_mover(term);
      e->add_sufficient(std::move(term));
    }
  }
  // The same moving side; globally also no other neighbour.
  if (part_moves)
    e->add_blocking_clause(beats);
  else
    e->add_blocking_absence(beats);
  if (global) e->add_blocking_absence(elsewhere);
  if (!e->has_blocking()) e->set_blocking();
  return e;
}

LinearDecomposer::Answer LinearDecomposer::movable(int part, const PartSet& node,
                                                   SeparabilityTest& separability, Table* table,
                                                   bool use_expressions) {
  PlanningContext& ctx = context();
  const int n = ctx.part_count();
  PartSet single(n);
  single.insert(part);
  PartSet rest = node;
  rest.erase(part);
  ++stats_.movable_calls;
  const auto from = [&](const PrecedenceExpression& e, const PeValue& v) {
    Answer a;
    a.movable = v.truth == Truth::t;
    if (a.movable) {
      const PrecedenceExpression::Sufficient& s = e.sufficient()[v.sufficient];
      a.split = s.part_moves ? FeasiblePartition{single, rest, s.motion}
                             : FeasiblePartition{rest, single, s.motion};
    }
    return a;
  };
  const bool global = ctx.request().linear.scope == PeScope::global;
  if (use_expressions) {
    if (global) {
      for (Kept& k : global_[part]) {
        ++stats_.pe_evaluations;
        ++k.evaluations;
        const PeValue v = k.expression->evaluate(node);
        if (v.truth == Truth::maybe) continue;
        ++stats_.pe_hits;
        ++k.hits;
        return from(*k.expression, v);
      }
    } else if (const auto& e = (*table)[part]) {
      ++stats_.pe_evaluations;
      const PeValue v = e->evaluate(node);
      if (v.truth != Truth::maybe) {
        ++stats_.pe_hits;
        return from(*e, v);
      }
    }
  }
  ++stats_.geometric_calls;
  Separation s = separability.test(single, rest);
  if (use_expressions) {
    std::shared_ptr<const PrecedenceExpression> e = expression_from(part, node, s);
    if (e != nullptr) {
      ++stats_.pe_created;
      if (global) {
        global_[part].push_back({e, 0, 0});
      } else {
        (*table)[part] = e;
      }
    } else if (!global) {
      (*table)[part] = nullptr;  // ?: recompute in this node's subassemblies
    }
  }
  Answer a;
  a.movable = s.separable;
  if (a.movable) {
    a.split = s.moving == MovingSide::first ? FeasiblePartition{single, rest, std::move(s.motion)}
                                            : FeasiblePartition{rest, single, std::move(s.motion)};
  }
  return a;
}

DecomposeOutcome LinearDecomposer::decompose(const PartSet& node, SeparabilityTest& separability,
                                             PartitionSink& sink) {
  check_node(node);
  PlanningContext& ctx = context();
  const int n = ctx.part_count();
  DecomposeOutcome r;
  if (node.size() < 2) return r;
  const LinearStats before = stats_;
  LinearStats nested;  // counted by the nodes decomposed from within the sink
  const bool use_expressions =
      ctx.request().linear.pe != PeKind::none && separability.geometric() && ctx.has_geometry();
  const bool local = use_expressions && ctx.request().linear.scope == PeScope::local;
  Table* table = nullptr;
  if (local) {
    auto it = local_.find(node);
    if (it == local_.end()) {
      // Inherited from the first parent (fig. 6.3's A-PARENT-OF), or ? everywhere at the root.
      Table inherited(static_cast<std::size_t>(n));
      if (auto p = parent_.find(node); p != parent_.end())
        if (auto pt = local_.find(p->second); pt != local_.end()) inherited = pt->second;
      it = local_.emplace(node, std::move(inherited)).first;
    }
    table = &it->second;  // std::map: stable while children are added
  }
  const bool connected = ctx.request().decompose.connected;
  const std::uint64_t every = ctx.request().decompose.progress_every;
  const std::vector<int> parts = node.members();
  for (const int part : parts) {
    // Two parts are one split, asked once: the second one taken away.
    if (parts.size() == 2 && part == parts[0]) continue;
    if (ctx.interrupt().triggered()) {
      r.interrupted = true;
      break;
    }
    PartSet rest = node;
    rest.erase(part);
    if (connected && !connected_within(neighbours_, rest)) continue;
    ++r.stats.candidates;
    if (every > 0 && r.stats.candidates % every == 0) sink.progress(r.stats.candidates);
    Answer a = movable(part, node, separability, table, use_expressions);
    if (!a.movable) continue;
    if (local && rest.size() >= 2) parent_.try_emplace(rest, node);
    // The sink may decompose other nodes before it returns (EXPAND's depth-first search for one
    // tree): their counts are theirs, not this node's.
    const LinearStats entering = stats_;
    const bool go_on = sink.feasible(std::move(a.split));
    nested += difference(stats_, entering);
    if (!go_on) {
      r.stopped = true;
      break;
    }
  }
  r.stats.linear = difference(difference(stats_, before), nested);
  return r;
}

}  // namespace grasp
