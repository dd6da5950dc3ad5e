// wecopt validate [--tier quick|full] [--scheme NAME] [--only ROW[,ROW]] [--db FILE]
//                 [--out DIR] [--threads N] [--catalogue FILE] [--seeds N [--perturbation A]]
//                 [--numerics KEY=VALUE ...] [--baseline REPORT.json]
//
// Runs the validation catalogue (studies/validation/catalogue.json) as a
// list study through the same store and worker pool as `wecopt run`: each
// case stored by its hash, answered from the cache when the same case ran
// under the same solver version, so a rerun only runs what changed or is
// missing. Then judges each row's figures against its band and writes
// report.md, report.json and the figures (SVG) to the output folder.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

#include "commands.hpp"
#include "option_walk.hpp"
#include "study_progress.hpp"
#include "validate/catalogue.hpp"
#include "validate/report.hpp"
#include "validate/row_evaluation.hpp"
#include "validate/row_plots.hpp"
#include "wecopt/solver/sha256.hpp"
#include "wecopt/db/store.hpp"
#include "wecopt/server/executor.hpp"
#include "wecopt/server/executor_options.hpp"
#include "wecopt/server/study_request.hpp"
#include "wecopt/server/worker_pool.hpp"
#include "wecopt/solver/run.hpp"

namespace wecopt::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace wecopt::validation;

std::atomic<bool> stop_requested{false};
void on_stop_signal(int) { stop_requested = true; }

const char* validate_usage =
    "usage: wecopt validate [--tier quick|full] [--scheme NAME] [--only ROW[,ROW]] [--db FILE]\n"
    "                       [--data DIR] [--out DIR] [--threads N] [--catalogue FILE]\n"
    "                       [--seeds N [--perturbation A]] [--numerics KEY=VALUE ...]\n"
    "                       [--baseline REPORT.json] [--accept-solver VERSION ...] [--report-only]\n\n"
    "Runs the validation catalogue: each row's cases (still tank, floating box, Table 3.1,\n"
    "section 6.2.1, JONSWAP, OWC, overtopping, point absorber, roll decay) at the tier's\n"
    "resolution, each figure beside its reference (theory, experiment or the thesis) and\n"
    "judged against the band the catalogue wrote for the tier. Writes DIR/report.md,\n"
    "DIR/report.json and the figures (SVG) beside them.\n\n"
    "  --tier T         quick (coarse, minutes; the CI run) or full (the thesis' resolutions,\n"
    "                   hours); default quick\n"
    "  --scheme NAME    sets numerics.scheme in every case (default: the solver's default)\n"
    "  --only ROWS      run only these rows (names, comma separated)\n"
    "  --db FILE        the study store (default DIR/validation.db); cases that ran before\n"
    "                   under the same solver version are answered from it\n"
    "  --data DIR       where cases write their results (default DIR/data)\n"
    "  --out DIR        the report's folder (default validation-TIER-SCHEME)\n"
    "  --threads N      cases run at once, one thread each (default: all cores)\n"
    "  --catalogue FILE the catalogue (default studies/validation/catalogue.json of the source)\n"
    "  --seeds N        each case N times: seed 0 as written, seeds 1..N-1 with an\n"
    "                   initial_perturbation of A dx (--perturbation, default 1e-6); each\n"
    "                   figure is the seeds' mean +- their standard deviation, judged on the mean\n"
    "  --numerics K=V   sets numerics.K to V (JSON, or a bare word) in every case, over the\n"
    "                   scheme's (repeatable; e.g. pair_precision=float): to measure an option\n"
    "  --baseline FILE  an earlier report.json (e.g. the default scheme's): each case's cost\n"
    "                   is also given as a multiple of that report's, and each figure beside\n"
    "                   that report's, the difference beyond or within the two ensembles' spread\n"
    "                   (twice the standard error of the difference of their means)\n"
    "  --accept-solver V finished cases of solver version V answer this run too (repeatable):\n"
    "                   for a solver change that moves no figure (a refactor proven bit-identical),\n"
    "                   so hours of full-tier runs are not spent again\n"
    "  --report-only    runs nothing and writes nothing to the store: the report of the cases\n"
    "                   that have finished (by their hash, under this or an accepted solver),\n"
    "                   each row with an unfinished case listed as not run; safe beside the\n"
    "                   process that runs the store's cases\n\n"
    "Exit status: 0 every band met, 1 a band missed (or a case failed), 2 bad usage or\n"
    "catalogue, 130 stopped (run the same command again to continue).\n";

struct ValidateOptions {
  Tier tier = Tier::quick;
  std::string scheme, db, data, out, baseline, catalogue = WECOPT_VALIDATION_CATALOGUE;
  std::set<std::string> only;
  std::vector<std::string> accepted_solver_versions;
  json numerics = json::object();
  int threads = 0, seeds = 1;
  double perturbation = 1e-6;
  bool help = false, report_only = false;
};

ValidateOptions parse_options(int argc, char** argv) {
  ValidateOptions o;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      o.help = true;
      continue;
    }
    if (a == "--report-only") {
      o.report_only = true;
      continue;
    }
    if (i + 1 >= argc) throw std::invalid_argument(a + (a.rfind("--", 0) == 0 ? " needs a value" : ": unexpected argument"));
    const std::string v = argv[++i];
    if (a == "--tier") o.tier = tier_from_string(v);
    else if (a == "--scheme") o.scheme = v;
    else if (a == "--db") o.db = v;
    else if (a == "--data") o.data = v;
    else if (a == "--out") o.out = v;
    else if (a == "--catalogue") o.catalogue = v;
    else if (a == "--baseline") o.baseline = v;
    else if (a == "--accept-solver") o.accepted_solver_versions.push_back(v);
    else if (a == "--seeds") o.seeds = integer_value(a, v, 1, 64);
    else if (a == "--perturbation") o.perturbation = number_value(a, v, 1e-12, 0.01);
    else if (a == "--numerics") {
      const auto eq = v.find('=');
      if (eq == std::string::npos || eq == 0)
        throw std::invalid_argument("--numerics needs KEY=VALUE, e.g. pair_precision=float (got \"" + v + "\")");
      const std::string key = v.substr(0, eq), value = v.substr(eq + 1);
      if (key == "scheme") throw std::invalid_argument("--numerics: the scheme is --scheme's");
      o.numerics[key] = json::accept(value) ? json::parse(value) : json(value);
    }
    else if (a == "--only") {
      std::stringstream s(v);
      for (std::string row; std::getline(s, row, ',');)
        if (!row.empty()) o.only.insert(row);
    } else if (a == "--threads") {
      o.threads = integer_value(a, v, 1, 256);
    } else {
      throw std::invalid_argument("unknown option " + a +
                                  " (allowed: --tier, --scheme, --only, --db, --data, --out, --threads, --catalogue, --baseline, "
                                  "--accept-solver, --seeds, --perturbation, --numerics, --report-only)");
    }
  }
  if (o.out.empty()) {
    o.out = std::string("validation-") + to_string(o.tier) + "-" + (o.scheme.empty() ? "default" : o.scheme);
    for (const auto& [key, value] : o.numerics.items()) o.out += "-" + key + "-" + (value.is_string() ? value.get<std::string>() : value.dump());
    if (o.seeds > 1) o.out += "-seeds" + std::to_string(o.seeds);
  }
  if (o.db.empty()) o.db = (fs::path(o.out) / "validation.db").string();
  if (o.data.empty()) o.data = (fs::path(o.out) / "data").string();
  return o;
}

// One case per variant of each chosen row in the tier and per seed; the
// row, variant and seed of each case by its name.
struct PlannedCase {
  const Row* row;
  const Variant* variant;
  int seed = 0;
};

// Seed 0 is the catalogue's case as written, so a run without --seeds and
// seed 0 of an ensemble are one case in the store.
json seeded_case(json c, const ValidateOptions& o, int seed) {
  for (const auto& [key, value] : o.numerics.items()) c["numerics"][key] = value;
  if (seed > 0) {
    c["name"] = c["name"].get<std::string>() + ".seed" + std::to_string(seed);
    c["initial_perturbation"] = {{"amplitude", o.perturbation}, {"seed", seed}};
  }
  return c;
}

json study_body(const Catalogue& catalogue, const ValidateOptions& o, std::map<std::string, PlannedCase>& planned) {
  json cases = json::array();
  for (const Row& row : catalogue.rows) {
    if (!o.only.empty() && !o.only.count(row.name)) continue;
    for (const Variant& v : row.variants) {
      if (!v.tiers.count(o.tier)) continue;
      for (int seed = 0; seed < o.seeds; ++seed) {
        json c = seeded_case(build_case(row, v, o.tier, o.scheme), o, seed);
        planned[c["name"].get<std::string>()] = {&row, &v, seed};
        cases.push_back({{"case", std::move(c)}});
      }
    }
  }
  if (cases.empty()) throw std::invalid_argument(std::string("no row of the catalogue runs in the ") + to_string(o.tier) + " tier" +
                                                 (o.only.empty() ? "" : " among --only's"));
  return {{"name", std::string("validate ") + to_string(o.tier) + " " + (o.scheme.empty() ? "default" : o.scheme)},
          {"description", "wecopt validate: the validation catalogue"},
          {"kind", "list"},
          {"cases", cases}};
}

// Runs the list study's cases with the local worker pool until none is queued or running.
std::int64_t run_cases(db::Store& store, const json& body, const ValidateOptions& o, const fs::path& data_dir) {
  db::NewStudy s = server::parse_study_request(body, {});
  // The solver version is in the key: the same command after a solver
  // change is a new study, so the report never shows an older solver's
  // figures as this one's; its cases are answered from the store only for
  // this version or one --accept-solver names. Under the same version the
  // command replays its study and continues where it stopped.
  s.idempotency_key = "wecopt-validate:" + wecopt::sha256_hex(body.dump() + solver_version());
  store.recover_interrupted(3);
  server::PoolOptions p;
  p.workers = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  p.threads_per_case = 1;  // many small cases: one thread each keeps every core busy
  p.data_dir = data_dir;
  const auto executor = server::make_executor(store, server::ExecutorSettings{}, p);
  const std::int64_t id = store.create_study(s).study_id;
  std::fprintf(stderr, "wecopt validate: study %lld in %s, %zu cases, %d at once\n", static_cast<long long>(id),
               o.db.c_str(), s.cases.size(), p.workers);
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  executor->start();
  StudyProgress progress("validate " + std::string(to_string(o.tier)), 0);
  db::CaseQuery running;
  running.state = db::CaseState::running;
  for (;;) {
    const auto st = store.study(id);
    progress.update(*st, store.list_cases(id, running).cases);
    if (st->counts.queued + st->counts.running == 0 || stop_requested) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
  }
  progress.finish();
  executor->shutdown();
  return id;
}

// `c` as Store::case_by_id gives it (its JSON and artifacts).
CaseRun case_run(const std::optional<db::CaseRecord>& c, const std::string& name, const fs::path& data_dir,
                 const PlannedCase& plan, double started_at) {
  CaseRun r;
  r.variant = plan.variant->name, r.case_name = name;
  if (!c) {
    r.state = "not finished", r.error = "not finished in the store (queued, running or not submitted)";
    return r;
  }
  r.case_json = c->case_json;
  r.state = db::to_string(c->state);
  r.solver_version = c->solver_version;
  r.error = c->error.value_or("");
  r.end_time = c->end_time;
  r.from_store = c->cached_from.has_value() || (c->finished_at && *c->finished_at < started_at);
  r.wall_seconds = c->wall_seconds.value_or(0);
  for (const auto& a : c->artifacts)
    if (a.name == "summary.json") r.dir = (data_dir / a.path).parent_path();
  if (r.state == "succeeded" && r.dir.empty()) r.state = "failed", r.error = "its summary.json is not in the store";
  if (r.state == "succeeded") {  // the run's own wall time, also for a case the cache answered
    std::ifstream in(r.dir / "summary.json");
    if (in) r.wall_seconds = json::parse(in).value("wall_seconds", r.wall_seconds);
  }
  return r;
}

void write_file(const fs::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

}  // namespace

int validate_main(int argc, char** argv) {
  ValidateOptions o;
  Catalogue catalogue;
  try {
    o = parse_options(argc, argv);
    if (o.help) return std::fputs(validate_usage, stdout), 0;
    catalogue = load_catalogue(o.catalogue);
    for (const auto& name : o.only) {
      bool found = false;
      for (const auto& row : catalogue.rows) found = found || row.name == name;
      if (!found) throw std::invalid_argument("--only: the catalogue has no row \"" + name + "\"");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wecopt validate: %s\n", e.what());
    return 2;
  }
  const auto started = std::chrono::steady_clock::now();
  const double started_unix = db::unix_now();
  try {
    std::map<std::string, PlannedCase> planned;
    json body;
    try {
      body = study_body(catalogue, o, planned);
      server::parse_study_request(body, {});
    } catch (const server::RequestError& e) {
      std::fprintf(stderr, "wecopt validate: the catalogue's cases have errors:\n");
      for (const auto& f : e.errors()) {
        const std::size_t i = std::stoul(f.field.substr(7));  // "/cases/N/..."
        std::fprintf(stderr, "  %s: %s: %s\n", body["cases"][i]["case"]["name"].get<std::string>().c_str(),
                     f.field.c_str(), f.message.c_str());
      }
      return 2;
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "wecopt validate: %s\n", e.what());
      return 2;
    }
    const fs::path out(o.out), data_dir = fs::absolute(o.data);
    fs::create_directories(out);
    if (fs::path(o.db).has_parent_path()) fs::create_directories(fs::path(o.db).parent_path());
    if (o.report_only && !fs::exists(o.db)) throw std::runtime_error("--report-only: there is no store " + o.db);
    db::Store store(o.db, solver_version());
    store.accept_solver_versions(o.accepted_solver_versions);
    std::vector<std::pair<std::string, std::optional<db::CaseRecord>>> finished;
    if (o.report_only) {
      for (const auto& c : server::parse_study_request(body, {}).cases) finished.emplace_back(c.name, store.finished_case(c.case_hash));
    } else {
      const std::int64_t id = run_cases(store, body, o, data_dir);
      if (stop_requested) {
        std::fprintf(stderr, "wecopt validate: stopped; run the same command again to continue\n");
        return 130;
      }
      for (const auto& c : store.list_cases(id, {}).cases) finished.emplace_back(c.name, store.case_by_id(c.id));
    }

    std::map<std::string, std::unique_ptr<RunFiles>> files;
    std::map<const Row*, std::vector<RunsByVariant>> runs_of_row;
    std::map<const Row*, std::vector<std::string>> unfinished;
    for (const auto& [name, c] : finished) {
      auto plan = planned.find(name);
      if (plan == planned.end()) continue;
      if (!c) unfinished[plan->second.row].push_back(name);
      auto& f = files[name] = std::make_unique<RunFiles>(case_run(c, name, data_dir, plan->second, started_unix));
      auto& seeds = runs_of_row[plan->second.row];
      seeds.resize(o.seeds);
      seeds[plan->second.seed][plan->second.variant->name] = f.get();
    }
    Report report;
    report.tier = to_string(o.tier);
    report.scheme = o.scheme.empty() ? "default" : o.scheme;
    report.solver_version = solver_version();
    report.catalogue = o.catalogue;
    report.numerics = o.numerics;
    report.seeds = o.seeds;
    report.perturbation = o.seeds > 1 ? o.perturbation : 0;
    report.baseline = o.baseline;
    report.report_only = o.report_only;
    for (const Row& row : catalogue.rows) {
      if (!o.only.empty() && !o.only.count(row.name)) continue;
      auto& seeds = runs_of_row[&row];
      seeds.resize(o.seeds);
      RowResult result = evaluate_row(row, o.tier, seeds);
      if (auto u = unfinished.find(&row); u != unfinished.end()) {
        std::string names;
        for (const auto& n : u->second) names += (names.empty() ? "" : ", ") + n;
        for (auto& k : result.checks) k.verdict = Verdict::not_run, k.value.reset(), k.difference_percent.reset(),
                                      k.note = "not finished in the store: " + names;
      }
      if (row.runs_in(o.tier) && !unfinished.count(&row))
        for (std::size_t k = 0; k < row.plots.size(); ++k) {
          const std::string file = row.name + (row.plots.size() > 1 ? "_" + std::to_string(k + 1) : "") + ".svg";
          try {
            write_file(out / file, chart_svg(row_plot(for_tier(row.plots[k], o.tier), row.variants.front().name, seeds.front())));
            result.figures.push_back(file);
          } catch (const FigureError& e) {
            std::fprintf(stderr, "wecopt validate: %s: no figure %s: %s\n", row.name.c_str(), file.c_str(), e.what());
          }
        }
      report.rows.push_back(std::move(result));
    }
    if (!o.baseline.empty()) {
      std::ifstream in(o.baseline);
      if (!in) throw std::runtime_error("--baseline: cannot open " + o.baseline);
      add_baseline(report, json::parse(in));
    }
    report.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    write_file(out / "report.json", report_json(report).dump(1) + "\n");
    const std::string md = report_markdown(report);
    write_file(out / "report.md", md);
    std::fputs(md.c_str(), stdout);
    const VerdictCounts n = count_verdicts(report);
    std::fprintf(stderr, "wecopt validate: %d met, %d missed, %d reported, %d not run; %s and %s in %s\n", n.met, n.missed,
                 n.reported, n.not_run, "report.md", "report.json", out.string().c_str());
    return exit_code(report);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wecopt validate: %s\n", e.what());
    return 1;
  }
}

}  // namespace wecopt::cli
