// Reads the unreachable stretches of a plan summary (docs/formats.md, S.plan.json v1).
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "check/check.hpp"

namespace kerf::check {

std::vector<geometry::Polyline> unreachable_from_plan(const std::string& plan_path) {
  std::ifstream in(plan_path, std::ios::binary);
  if (!in) throw formats::InputError(plan_path, "", "cannot open the plan file");
  std::ostringstream text;
  text << in.rdbuf();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range for 1e400
    throw formats::InputError(plan_path, "", std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object() || j.value("format", "") != "kerf-plan")
    throw formats::InputError(plan_path, "", "not a kerf plan summary (\"format\": \"kerf-plan\" missing)");
  if (!j.contains("version") || !j["version"].is_number_integer() || j["version"].get<int>() != 1)
    throw formats::InputError(plan_path, "version",
                              "unsupported plan version " + (j.contains("version") ? j["version"].dump() : "(none)") +
                                  " (this kerf reads version 1)");
  if (!j.contains("unreachable") || !j["unreachable"].is_array())
    throw formats::InputError(plan_path, "unreachable", "missing or not an array");
  std::vector<geometry::Polyline> out;
  const nlohmann::json& list = j["unreachable"];
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string where = "unreachable[" + std::to_string(i) + "].points";
    const nlohmann::json& u = list[i];
    if (!u.is_object() || !u.contains("points") || !u["points"].is_array())
      throw formats::InputError(plan_path, where, "missing or not an array");
    geometry::Polyline pl;
    for (const nlohmann::json& p : u["points"]) {
      if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
        throw formats::InputError(plan_path, where, "every point must be [x, y]");
      const geometry::Point q{p[0].get<double>(), p[1].get<double>()};
      if (!geometry::is_finite(q)) throw formats::InputError(plan_path, where, "a coordinate is not finite");
      pl.push_back(q);
    }
    if (pl.empty()) throw formats::InputError(plan_path, where, "no points");
    out.push_back(std::move(pl));
  }
  return out;
}

}  // namespace kerf::check
