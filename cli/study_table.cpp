#include "study_table.hpp"

#include <algorithm>
#include <cstdio>
#include <ostream>
#include <set>
#include <vector>

namespace wecopt::cli {
namespace {

using Row = std::vector<std::string>;

std::string cell(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_number_float()) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v.get<double>());
    return buf;
  }
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

void write_rows(std::ostream& out, const Row& header, const std::vector<Row>& rows, bool csv) {
  if (csv) {
    for (const Row* r : [&] {
           std::vector<const Row*> all{&header};
           for (const auto& x : rows) all.push_back(&x);
           return all;
         }()) {
      for (std::size_t k = 0; k < r->size(); ++k) out << (k ? "," : "") << csv_cell((*r)[k]);
      out << "\n";
    }
    return;
  }
  std::vector<std::size_t> width(header.size());
  for (std::size_t k = 0; k < header.size(); ++k) width[k] = header[k].size();
  for (const auto& r : rows)
    for (std::size_t k = 0; k < r.size() && k < width.size(); ++k) width[k] = std::max(width[k], r[k].size());
  auto line = [&](const Row& r) {
    for (std::size_t k = 0; k < r.size(); ++k) {
      out << (k ? "  " : "") << r[k];
      if (k + 1 < r.size()) out << std::string(width[k] - r[k].size(), ' ');
    }
    out << "\n";
  };
  line(header);
  for (const auto& r : rows) line(r);
}

std::vector<std::string> keys_of(const nlohmann::json& rows, const char* field) {
  std::vector<std::string> keys;
  std::set<std::string> seen;
  for (const auto& r : rows)
    if (r.contains(field))
      for (const auto& [k, v] : r[field].items())
        if (seen.insert(k).second) keys.push_back(k);
  return keys;
}

// A driven study: one row per evaluation.
void write_evaluations(std::ostream& out, const nlohmann::json& study, bool csv) {
  const nlohmann::json& history = study["history"];
  const auto variables = keys_of(history, "variables");
  const auto figures = keys_of(history, "figures");
  Row header{"evaluation"};
  header.insert(header.end(), variables.begin(), variables.end());
  header.push_back("dx_fraction");
  header.insert(header.end(), figures.begin(), figures.end());
  for (const char* h : {"objective", "best_so_far", "cases", "failure"}) header.push_back(h);
  std::vector<Row> rows;
  for (const auto& e : history) {
    Row r{cell(e["evaluation"])};
    for (const auto& v : variables) r.push_back(cell(e["variables"].value(v, nlohmann::json())));
    r.push_back(cell(e["dx_fraction"]));
    for (const auto& f : figures) r.push_back(cell(e["figures"].value(f, nlohmann::json())));
    r.push_back(cell(e["objective"]));
    r.push_back(cell(e["best_so_far"]));
    std::string ids;
    for (const auto& c : e["cases"]) ids += (ids.empty() ? "" : " ") + cell(c);
    r.push_back(ids);
    r.push_back(cell(e["failure"]));
    rows.push_back(std::move(r));
  }
  write_rows(out, header, rows, csv);
  if (csv) return;
  if (study.contains("best") && !study["best"].is_null()) {
    const auto& b = study["best"];
    out << "\nbest: " << b["variables"].dump() << "  " << study["objective"].value("figure", "objective")
        << " = " << cell(b["objective"]) << "  (evaluation " << cell(b["evaluation"]) << ", dx/depth "
        << cell(b["dx_fraction"]) << ")\n";
  }
  if (study.contains("main_effects")) {
    out << "\nmain effects (mean objective per level):\n";
    for (const auto& m : study["main_effects"]) {
      out << "  " << m["variable"].get<std::string>() << ":";
      for (std::size_t k = 0; k < m["levels"].size(); ++k)
        out << "  " << cell(m["levels"][k]) << " -> " << cell(m["mean_objective"][k]);
      out << "\n";
    }
  }
  if (study.contains("fidelity")) {
    const auto& f = study["fidelity"];
    out << "\nre-run at finer dx " << f["dx_fractions"].dump() << ": ranking "
        << (f.value("ranking_held", false) ? "held" : "changed") << "\n";
    for (const auto& d : f["designs"])
      out << "  " << d["variables"].dump() << "  objective " << d["objective_by_fidelity"].dump()
          << "  change " << cell(d["objective_change"]) << "\n";
  }
}

// A named list of cases: one row per case.
void write_cases(std::ostream& out, const nlohmann::json& study, bool csv) {
  const nlohmann::json& cases = study["cases"];
  const auto results = keys_of(cases, "results");
  Row header{"case", "name", "state", "attempts", "cached_from"};
  header.insert(header.end(), results.begin(), results.end());
  std::vector<Row> rows;
  for (const auto& c : cases) {
    Row r{cell(c["id"]), cell(c["name"]), cell(c["state"]), cell(c["attempts"]), cell(c["cached_from"])};
    for (const auto& k : results) r.push_back(cell(c["results"].value(k, nlohmann::json())));
    rows.push_back(std::move(r));
  }
  write_rows(out, header, rows, csv);
}

}  // namespace

void write_study_results(std::ostream& out, const nlohmann::json& study, const std::string& format) {
  if (format == "json") {
    out << study.dump(2) << "\n";
    return;
  }
  const bool csv = format == "csv";
  if (study.contains("history")) write_evaluations(out, study, csv);
  else write_cases(out, study, csv);
}

std::string study_status_line(const nlohmann::json& s) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-5s %-10s %-10s %5.1f%%  %d/%d cases", cell(s["id"]).c_str(),
                cell(s["kind"]).c_str(), cell(s["state"]).c_str(), 100 * s.value("progress", 0.0),
                s["counts"].value("succeeded", 0), s["counts"].value("total", 0));
  std::string line = buf;
  line += "  " + s.value("name", std::string());
  if (s.contains("best") && !s["best"].is_null())
    line += "  best " + s["best"]["variables"].dump() + " = " + cell(s["best"]["objective"]);
  return line;
}

}  // namespace wecopt::cli
