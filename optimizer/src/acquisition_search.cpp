#include "acquisition_search.hpp"

#include <algorithm>

#include <nlopt.h>

namespace wecopt::opt {

namespace {

struct Context {
  const std::function<double(const std::vector<double>&)>* f;
  const DesignSpace* space;
};

double negated(unsigned n, const double* u, double*, void* data) {
  const auto& c = *static_cast<const Context*>(data);
  return -(*c.f)(c.space->project_unit(std::vector<double>(u, u + n)));
}

void run(nlopt_algorithm algorithm, int max_evaluations, std::vector<double>& u, Context& context) {
  const unsigned n = unsigned(u.size());
  nlopt_opt opt = nlopt_create(algorithm, n);
  const std::vector<double> lower(n, 0.0), upper(n, 1.0);
  nlopt_set_lower_bounds(opt, lower.data());
  nlopt_set_upper_bounds(opt, upper.data());
  nlopt_set_min_objective(opt, &negated, &context);
  nlopt_set_maxeval(opt, max_evaluations);
  nlopt_set_xtol_rel(opt, 1e-6);
  double f = 0;
  nlopt_optimize(opt, u.data(), &f);
  nlopt_destroy(opt);
}

}  // namespace

std::vector<AcquisitionCandidate> search_acquisition(const std::function<double(const std::vector<double>&)>& f,
                                                     const DesignSpace& space, std::mt19937_64& rng) {
  const std::size_t d = space.dimension();
  Context context{&f, &space};
  std::vector<AcquisitionCandidate> pool;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (std::size_t k = 0; k < 256 * d; ++k) {
    std::vector<double> u(d);
    for (auto& v : u) v = uniform(rng);
    u = space.project_unit(u);
    pool.push_back({u, f(u)});
  }
  std::vector<double> global(d, 0.5);
  run(NLOPT_GN_DIRECT_L, int(150 * d), global, context);
  global = space.project_unit(global);
  pool.push_back({global, f(global)});
  std::stable_sort(pool.begin(), pool.end(), [](const auto& a, const auto& b) { return a.value > b.value; });

  std::vector<AcquisitionCandidate> out;
  const std::size_t local_starts = std::min<std::size_t>(5, pool.size());
  for (std::size_t k = 0; k < local_starts; ++k) {
    std::vector<double> u = pool[k].u;
    run(NLOPT_LN_BOBYQA, int(60 * d + 40), u, context);
    u = space.project_unit(u);
    out.push_back({u, f(u)});
  }
  out.insert(out.end(), pool.begin(), pool.end());
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.value > b.value; });
  return out;
}

}  // namespace wecopt::opt
