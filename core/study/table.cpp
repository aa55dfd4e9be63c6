#include "core/study/table.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/io/json_support.hpp"
#include "core/study/analysis.hpp"

namespace shellsph::study {

namespace {

using json_support::Json;

double number_or_nan(const Json& j) {
  return j.is_number() ? j.get<double>() : std::nan("");
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return q + "\"";
}

std::string md_cell(const std::string& s) {
  std::string out;
  for (const char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c == '\n' ? ' ' : c);
  return out;
}

const QuantityResult* find(const StudyRow& r, const std::string& name) {
  for (const QuantityResult& q : r.quantities)
    if (q.name == name) return &q;
  return nullptr;
}

// Signed error (computed - expected) / expected in percent (+: larger in magnitude, same sign),
// "" when not measured.
std::string signed_percent(const QuantityResult* q) {
  if (!q || !q->measured || q->expected == 0)
    return q && q->measured ? number_text(q->rel_error, "%.3g") : "";
  return number_text(100.0 * (q->computed - q->expected) / q->expected, "%+.2f");
}

std::string count_text(int n) {
  return n > 0 ? std::to_string(n) : std::string();
}

Json number_json(double v) {
  return std::isfinite(v) ? Json(v) : Json();
}

std::string md_row(const std::vector<std::string>& cells) {
  std::string line = "|";
  for (const std::string& c : cells) line += " " + md_cell(c) + " |";
  return line + "\n";
}

std::string orders_markdown(const Study& s) {
  const std::vector<OrderEstimate> orders = observed_orders(s);
  if (orders.empty()) return "";
  std::string out =
      "\n## Observed convergence order\n\nSlope of log(relative error) against log(spacing): "
      "all successful resolutions (least squares) and the two finest.\n\n";
  out += md_row({"setting", "quantity", "points", "order (all)", "order (two finest)", "note"});
  out += "|---|---|---|---|---|---|\n";
  for (const OrderEstimate& e : orders)
    out +=
        md_row({e.setting.empty() ? "-" : e.setting, e.quantity, std::to_string(e.spacing.size()),
                number_text(e.order, "%.2f"), number_text(e.finest_order, "%.2f"), e.note});
  return out;
}

}  // namespace

std::string number_text(double v, const char* format) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::vector<std::string> quantity_names(const Study& s) {
  std::vector<std::string> names;
  for (const StudyRow& r : s.rows)
    for (const QuantityResult& q : r.quantities) {
      bool seen = false;
      for (const std::string& n : names) seen |= n == q.name;
      if (!seen) names.push_back(q.name);
    }
  return names;
}

void read_run_report(const std::string& json_line, StudyRow& row) {
  const Json j = Json::parse(json_line, nullptr, false);
  if (!j.is_object()) throw std::runtime_error("the run report is not a JSON object");
  row.particles = j.value("particles", row.particles);
  row.stress_points = j.value("stress_points", row.stress_points);
  row.steps = j.value("steps", row.steps);
  if (j.contains("wall_s") && j["wall_s"].is_number()) row.wall_s = j["wall_s"].get<double>();
  // The run's own high-water mark (VmHWM of the program it executed) replaces the one wait4
  // gave: on Linux a child's ru_maxrss also counts the pages it shared with the study process
  // between fork and exec, so after the first run every small run showed the study's own
  // resident memory (74 MB for runs of 12-16 MB, measured).
  if (j.contains("peak_memory_mb") && j["peak_memory_mb"].is_number())
    row.peak_memory_mb = j["peak_memory_mb"].get<double>();
  if (j.contains("dt") && j["dt"].is_number()) row.dt = j["dt"].get<double>();
  if (j.contains("dt_stable") && j["dt_stable"].is_number())
    row.dt_stable = j["dt_stable"].get<double>();
  row.status = j.value("status", row.status);
  row.message = j.value("message", row.message);
  if (!j.contains("reference") || !j["reference"].is_array()) return;
  row.quantities.clear();
  for (const Json& x : j["reference"]) {
    QuantityResult q;
    q.name = x.value("quantity", std::string("?"));
    q.expected = number_or_nan(x.value("expected", Json()));
    q.computed = number_or_nan(x.value("computed", Json()));
    q.rel_error = number_or_nan(x.value("rel_error", Json()));
    const std::string source = x.value("source", std::string());
    q.measured = std::isfinite(q.computed) && std::isfinite(q.rel_error) &&
                 source.find("not measurable") == std::string::npos;
    if (!q.measured) q.rel_error = std::nan("");
    row.quantities.push_back(q);
  }
}

std::string row_json(const StudyRow& r) {
  Json j = Json::object();
  j["run"] = r.run;
  j["values"] = r.values;
  j["status"] = r.status;
  j["message"] = r.message;
  j["particles"] = r.particles, j["stress_points"] = r.stress_points, j["steps"] = r.steps;
  j["wall_s"] = number_json(r.wall_s), j["process_s"] = number_json(r.process_s);
  j["peak_memory_mb"] = number_json(r.peak_memory_mb);
  j["dt"] = number_json(r.dt), j["dt_stable"] = number_json(r.dt_stable);
  j["concurrent"] = r.concurrent, j["threads"] = r.threads, j["job"] = r.job, j["node"] = r.node;
  Json qs = Json::array();
  for (const QuantityResult& q : r.quantities)
    qs.push_back({{"name", q.name},
                  {"expected", number_json(q.expected)},
                  {"computed", number_json(q.computed)},
                  {"rel_error", number_json(q.rel_error)},
                  {"measured", q.measured}});
  j["quantities"] = qs;
  return j.dump();
}

StudyRow row_from_json(const std::string& text) {
  const Json j = Json::parse(text, nullptr, false);
  if (!j.is_object() || !j.contains("status") || !j["status"].is_string())
    throw std::runtime_error("not a study row record");
  StudyRow r;
  try {
    r.run = j.value("run", 0);
    if (j.contains("values") && j["values"].is_array())
      for (const Json& v : j["values"])
        r.values.push_back(v.is_string() ? v.get<std::string>() : v.dump());
    r.status = j["status"].get<std::string>();
    r.message = j.value("message", std::string());
    r.particles = j.value("particles", 0L), r.stress_points = j.value("stress_points", 0L);
    r.steps = j.value("steps", 0L);
    r.wall_s = number_or_nan(j.value("wall_s", Json())),
    r.process_s = number_or_nan(j.value("process_s", Json()));
    r.peak_memory_mb = number_or_nan(j.value("peak_memory_mb", Json()));
    r.dt = number_or_nan(j.value("dt", Json())),
    r.dt_stable = number_or_nan(j.value("dt_stable", Json()));
    r.concurrent = j.value("concurrent", 0), r.threads = j.value("threads", 0);
    r.job = j.value("job", std::string()), r.node = j.value("node", std::string());
    if (j.contains("quantities") && j["quantities"].is_array())
      for (const Json& x : j["quantities"]) {
        QuantityResult q;
        q.name = x.value("name", std::string("?"));
        q.expected = number_or_nan(x.value("expected", Json()));
        q.computed = number_or_nan(x.value("computed", Json()));
        q.rel_error = number_or_nan(x.value("rel_error", Json()));
        q.measured = x.value("measured", false) && std::isfinite(q.computed);
        r.quantities.push_back(q);
      }
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("not a study row record: ") + e.what());
  }
  return r;
}

std::string study_csv(const Study& s) {
  const std::vector<std::string> names = quantity_names(s);
  std::string out;
  for (const Variation& v : s.variations) out += csv_field(v.path) + ",";
  out += "particles,stress_points,steps,wall_s,process_s,peak_memory_mb,dt";
  for (const std::string& n : names)
    out += "," + csv_field(n + " computed") + "," + csv_field(n + " rel_error");
  out += ",status,message,run,concurrent_runs,threads,job,node\n";
  for (const StudyRow& r : s.rows) {
    for (std::size_t k = 0; k < s.variations.size(); ++k)
      out += csv_field(k < r.values.size() ? r.values[k] : "") + ",";
    out += std::to_string(r.particles) + "," + std::to_string(r.stress_points) + "," +
           std::to_string(r.steps) + "," + number_text(r.wall_s) + "," + number_text(r.process_s) +
           "," + number_text(r.peak_memory_mb, "%.1f") + "," + (r.dt > 0 ? number_text(r.dt) : "");
    for (const std::string& n : names) {
      const QuantityResult* q = find(r, n);
      const bool ok = q && q->measured;
      out += "," + (ok ? number_text(q->computed, "%.8g") : "") + "," +
             (ok ? number_text(q->rel_error, "%.6g") : "");
    }
    out += "," + csv_field(r.status) + "," + csv_field(r.message) + "," + count_text(r.run) + "," +
           count_text(r.concurrent) + "," + count_text(r.threads) + "," + csv_field(r.job) + "," +
           csv_field(r.node) + "\n";
  }
  return out;
}

std::string study_markdown(const Study& s) {
  const std::vector<std::string> names = quantity_names(s);
  std::string out = "# Study of " + s.case_name + "\n\n";
  if (!s.command.empty()) out += "Reproduce with:\n\n```\n" + s.command + "\n```\n\n";
  if (!s.execution.empty()) out += "Executed: " + s.execution + "\n\n";
  out += "Errors are signed, (computed - expected) / expected in % (+: larger in magnitude).\n\n";
  std::vector<std::string> head;
  for (const Variation& v : s.variations) head.push_back(v.path);
  for (const char* h : {"particles", "stress points", "steps", "wall [s]", "memory [MB]"})
    head.push_back(h);
  for (const std::string& n : names) head.push_back(n + " error [%]");
  head.push_back("status");
  out += md_row(head) + "|";
  for (std::size_t i = 0; i < head.size(); ++i) out += "---|";
  out += "\n";
  for (const StudyRow& r : s.rows) {
    std::vector<std::string> cells = r.values;
    cells.resize(s.variations.size());
    cells.insert(cells.end(), {std::to_string(r.particles), std::to_string(r.stress_points),
                               std::to_string(r.steps), number_text(r.wall_s, "%.3g"),
                               number_text(r.peak_memory_mb, "%.0f")});
    for (const std::string& n : names) cells.push_back(signed_percent(find(r, n)));
    cells.push_back(r.status);
    out += md_row(cells);
  }
  out += orders_markdown(s);
  std::string failures;
  for (std::size_t i = 0; i < s.rows.size(); ++i)
    if (!s.rows[i].message.empty() && s.rows[i].status != "converged" &&
        s.rows[i].status != "completed")
      failures += "- run " + std::to_string(i + 1) + " (" + s.rows[i].status +
                  "): " + s.rows[i].message + "\n";
  if (!failures.empty()) out += "\n## Runs that did not succeed\n\n" + failures;
  return out;
}

}  // namespace shellsph::study
