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
  }
  return "?";
}

std::vector<std::string> method_names() {
  return {std::string(to_string(Method::generate_test)), std::string(to_string(Method::partition))};
}

Method parse_method(std::string_view name) {
  for (Method m : {Method::generate_test, Method::partition})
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

}  // namespace grasp
