#include "make_strategy.hpp"

#include "fixed_points_strategy.hpp"
#include "multi_fidelity_strategy.hpp"
#include "nlopt_strategy.hpp"
#include "surrogate_strategy.hpp"

namespace wecopt::opt {

namespace {

struct ScreeningFactory {
  const StudySpec& spec;
  Ledger& ledger;
  std::unique_ptr<Strategy> operator()(const GridMethod&) const {
    return std::make_unique<FixedPointsStrategy>(ledger, full_factorial(spec), 0);
  }
  std::unique_ptr<Strategy> operator()(const ListMethod& m) const {
    return std::make_unique<FixedPointsStrategy>(ledger, m.points, 0);
  }
  std::unique_ptr<Strategy> operator()(const NloptMethod& m) const {
    return std::make_unique<NloptStrategy>(spec, ledger, m);
  }
  std::unique_ptr<Strategy> operator()(const SurrogateMethod& m) const {
    return std::make_unique<SurrogateStrategy>(spec, ledger, m);
  }
};

}  // namespace

std::unique_ptr<Strategy> make_strategy(const StudySpec& spec, Ledger& ledger) {
  auto screening = std::visit(ScreeningFactory{spec, ledger}, spec.method);
  if (!spec.resolution.multi_fidelity()) return screening;
  return std::make_unique<MultiFidelityStrategy>(spec, ledger, std::move(screening));
}

}  // namespace wecopt::opt
