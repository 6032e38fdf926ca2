#include "plugin/scenario/ego_conditions.h"

#include <cmath>

#include "common/errors.h"
#include "common/format.h"
#include "policy/learning/components.h"

namespace ft {

void EgoConditions::Check(const std::string& prefix) const {
  if (speed && !(std::isfinite(*speed) && *speed > 0)) {
    throw InputError(prefix + "speed: expected a positive number of m/s, got " + Num(*speed));
  }
  if (lag && !(std::isfinite(*lag) && *lag >= 0)) throw InputError(prefix + "lag: expected s >= 0, got " + Num(*lag));
  if (delay && !(std::isfinite(*delay) && *delay >= 0)) {
    throw InputError(prefix + "delay: expected s >= 0, got " + Num(*delay));
  }
}

EgoConditionRanges EgoConditionRanges::Fixed(const EgoConditions& c) {
  EgoConditionRanges r;
  if (c.speed) r.speed = Range{*c.speed, *c.speed};
  if (c.lag) r.lag = Range{*c.lag, *c.lag};
  if (c.delay) r.delay = Range{*c.delay, *c.delay};
  return r;
}

std::pair<double, ActuatorParams> EgoConditionRanges::Draw(Rng& rng, double own_speed, const ActuatorParams& own) const {
  const auto draw = [&](const std::optional<Range>& range, double mine) {
    return !range ? mine : range->first + (range->second - range->first) * rng.Uniform();
  };
  const auto top = [&](const std::optional<Range>& range, double mine) { return !range ? mine : range->second; };
  // No draw for the share when it is 0: configs without it draw as before it existed. The actuator is drawn
  // before the speed: the order the bundled policies were trained with.
  ActuatorParams actuator;
  if (slow_share > 0 && rng.Uniform() < slow_share) {
    actuator = ActuatorParams{top(lag, own.lag), top(delay, own.delay)};
  } else {
    actuator.lag = draw(lag, own.lag);
    actuator.delay = draw(delay, own.delay);
  }
  return {draw(speed, own_speed), actuator};
}

}  // namespace ft
