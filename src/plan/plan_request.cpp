// Names of the request's enums (the CLI's and the JSON's words).
#include "grasp/plan/plan_request.h"

#include <string>

#include "grasp/model/error.h"

namespace grasp {

namespace {

std::string choices(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += names[i];
  }
  return out;
}

}  // namespace

std::string_view to_string(Method method) {
  switch (method) {
    case Method::generate_test:
      return "generate-test";
    case Method::partition:
      return "partition";
    case Method::linear:
      return "linear";
  }
  return "?";
}

std::vector<std::string> method_names() {
  return {std::string(to_string(Method::generate_test)), std::string(to_string(Method::partition)),
          std::string(to_string(Method::linear))};
}

Method parse_method(std::string_view name) {
  for (Method m : {Method::generate_test, Method::partition, Method::linear})
    if (name == to_string(m)) return m;
  std::string known;
  for (const std::string& n : method_names()) known += (known.empty() ? "" : ", ") + n;
  throw Error("unknown decomposition method '" + std::string(name) + "' (known: " + known + ")");
}

std::string_view to_string(GraphMode mode) { return mode == GraphMode::one ? "one" : "full"; }

GraphMode parse_graph_mode(std::string_view name) {
  if (name == "full") return GraphMode::full;
  if (name == "one") return GraphMode::one;
  throw Error("unknown graph mode '" + std::string(name) + "' (choose " + choices({"full", "one"}) +
              ")");
}

std::string_view to_string(MotionModel m) {
  switch (m) {
    case MotionModel::translations:
      return "translations";
    case MotionModel::hybrid:
      return "hybrid";
    case MotionModel::rigid:
      return "rigid";
  }
  return "?";
}

MotionModel parse_motion_model(std::string_view name) {
  if (name == "translations") return MotionModel::translations;
  if (name == "hybrid") return MotionModel::hybrid;
  if (name == "rigid") return MotionModel::rigid;
  throw Error("unknown motion model '" + std::string(name) + "' (choose " +
              choices({"translations", "hybrid", "rigid"}) + ")");
}

std::string_view to_string(PeKind k) {
  switch (k) {
    case PeKind::none:
      return "none";
    case PeKind::simple:
      return "simple";
    case PeKind::contact:
      return "contact";
    case PeKind::descriptive:
      return "descriptive";
  }
  return "?";
}

PeKind parse_pe_kind(std::string_view name) {
  for (PeKind k : {PeKind::none, PeKind::simple, PeKind::contact, PeKind::descriptive})
    if (name == to_string(k)) return k;
  throw Error("unknown precedence expressions '" + std::string(name) + "' (choose " +
              choices({"none", "simple", "contact", "descriptive"}) + ")");
}

std::string_view to_string(PeScope s) { return s == PeScope::local ? "local" : "global"; }

PeScope parse_pe_scope(std::string_view name) {
  if (name == "local") return PeScope::local;
  if (name == "global") return PeScope::global;
  throw Error("unknown precedence-expression scope '" + std::string(name) + "' (choose " +
              choices({"local", "global"}) + ")");
}

}  // namespace grasp
