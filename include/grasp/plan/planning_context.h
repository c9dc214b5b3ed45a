// Everything a planning run shares between its DECOMPOSE method, SEPARABLE and EXPAND, built
// once per run (the analogue of OMPL's ProblemDefinition + SpaceInformation): the assembly and
// its connection graph, the request, the tolerances, and the caches that make later questions
// cheap — the sweeper with its PREVIOUS-SWEEPS memo (§3.4.2), the exact-cone memo of local
// freedom, the parts' symmetries — and the path planner.
//
//   grasp::PlanningContext ctx(assembly, graph, request);
//   std::unique_ptr<grasp::Decomposer> d = grasp::make_decomposer(grasp::Method::generate_test,
//   ctx); grasp::GeometricSeparability sep(ctx); grasp::PlanResult r = grasp::plan(ctx, *d, sep);
//
// A context over a connection graph alone (no assembly) serves the methods that need only the
// topology and the constraints; asking it for geometry (sweeper, symmetries) throws grasp::Error.
// The assembly, the graph and the path planner must outlive the context. Not thread-safe.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "grasp/contact/connection_graph.h"
#include "grasp/contact/symmetry.h"
#include "grasp/model/assembly.h"
#include "grasp/model/part_set.h"
#include "grasp/motion/local_freedom.h"
#include "grasp/plan/plan_request.h"
#include "grasp/sweep/valid_motion.h"

namespace grasp {

class PlanningContext {
 public:
  // Throws grasp::Error when the graph is not the assembly's (another part count).
  PlanningContext(const Assembly& assembly, const ConnectionGraph& graph, PlanRequest request = {});
  explicit PlanningContext(const ConnectionGraph& graph, PlanRequest request = {});
  // The context keeps references: temporaries would dangle.
  PlanningContext(const Assembly&&, const ConnectionGraph&, PlanRequest = {}) = delete;
  PlanningContext(const Assembly&, const ConnectionGraph&&, PlanRequest = {}) = delete;
  explicit PlanningContext(const ConnectionGraph&&, PlanRequest = {}) = delete;
  PlanningContext(const PlanningContext&) = delete;
  PlanningContext& operator=(const PlanningContext&) = delete;
  ~PlanningContext();

  [[nodiscard]] const PlanRequest& request() const { return request_; }
  [[nodiscard]] const ConnectionGraph& graph() const { return *graph_; }
  [[nodiscard]] int part_count() const { return graph_->part_count; }
  [[nodiscard]] bool has_geometry() const { return assembly_ != nullptr; }
  // Throws grasp::Error for a context without geometry.
  [[nodiscard]] const Assembly& assembly() const;

  // The run's deadline and cancel token (the request's).
  [[nodiscard]] const Interrupt& interrupt() const { return request_.interrupt; }
  // Not owned; null: path planning off.
  [[nodiscard]] PathPlanner* path_planner() const { return request_.path_planner; }

  // The sweeps' length tolerance: the request's, else the connection graph's.
  [[nodiscard]] double tolerance() const;
  // The request's freedom options, with `cache` pointing at the context's exact-cone memo and
  // the connection graph's angular tolerance.
  [[nodiscard]] const FreedomOptions& freedom() const { return freedom_; }
  [[nodiscard]] ConeCache& cones() { return *cones_; }

  // VALID-MOTION with PREVIOUS-SWEEPS over the assembly, made on first use.
  [[nodiscard]] Sweeper& sweeper();
  // Its counters; all zero when no sweep was asked.
  [[nodiscard]] SweepCacheStats sweep_stats() const;
  // part_symmetry of every part, computed on first use (the rigid model's useless motions).
  [[nodiscard]] const std::vector<PartSymmetry>& part_symmetries();

  // The parts linked to `part` in the connection graph.
  [[nodiscard]] const PartSet& neighbours(int part) const;
  // The groups of two or more parts joined by the assembly's declared fixed pairs (connected
  // components, in order of their lowest part): units that are never taken apart. Empty without
  // geometry.
  [[nodiscard]] const std::vector<PartSet>& units() const { return units_; }

 private:
  const Assembly* assembly_ = nullptr;
  const ConnectionGraph* graph_;
  PlanRequest request_;
  FreedomOptions freedom_;
  std::unique_ptr<ConeCache> cones_;
  std::unique_ptr<Sweeper> sweeper_;
  std::vector<PartSymmetry> symmetries_;
  bool symmetries_ready_ = false;
  std::vector<PartSet> neighbours_;
  std::vector<PartSet> units_;
};

// The groups of two or more parts joined by the declared fixed pairs (connected components).
[[nodiscard]] std::vector<PartSet> fixed_groups(const Assembly& assembly);

}  // namespace grasp
