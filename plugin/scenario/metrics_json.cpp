#include "plugin/scenario/metrics_json.h"

namespace ft {

nlohmann::json MetricsToJson(const Metrics& m) {
  return {{"scenario", m.scenario},
          {"controller", m.controller},
          {"plant", m.plant},
          {"seed", m.seed},
          {"steps", m.steps},
          {"sim_time_s", m.sim_time_s},
          {"completed", m.completed},
          {"collisions", m.collisions},
          {"off_lane_steps", m.off_lane_steps},
          {"lateral_rmse_m", m.lateral_rmse_m},
          {"lateral_p95_m", m.lateral_p95_m},
          {"lateral_max_m", m.lateral_max_m},
          {"heading_rmse_rad", m.heading_rmse_rad},
          {"steer_rate_rms", m.steer_rate_rms},
          {"lat_jerk_rms", m.lat_jerk_rms},
          {"mean_speed_mps", m.mean_speed_mps},
          {"speed_ratio", m.speed_ratio},
          {"wall_time_s", m.wall_time_s},
          {"sumo_step_us", m.sumo_step_us},
          {"control_step_us", m.control_step_us},
          {"front_lateral_rmse_m", m.front_lateral_rmse_m},
          {"front_lateral_max_m", m.front_lateral_max_m},
          // JSON has no infinity: null when the ego never closed on a leader.
          {"min_ttc_s", m.min_ttc_s < 1e299 ? nlohmann::json(m.min_ttc_s) : nlohmann::json(nullptr)},
          {"insertion_wait_s", m.insertion_wait_s},
          {"ego_wait_s", m.ego_wait_s},
          {"ego_wait_signal_s", m.ego_wait_signal_s},
          {"ego_wait_right_of_way_s", m.ego_wait_right_of_way_s},
          {"ego_wait_traffic_s", m.ego_wait_traffic_s},
          {"insertion_collisions", m.insertion_collisions},
          {"ego_jumps", m.ego_jumps},
          {"sumo_s_max_error_m", m.sumo_s_max_error_m},
          {"lane_placements", m.lane_placements},
          {"lane_drives", m.lane_drives},
          {"xy_placements", m.xy_placements},
          {"reference_repairs", m.reference_repairs},
          {"reference_max_ease_m", m.reference_max_ease_m},
          {"shield", m.shield},
          {"shield_interventions", m.shield_interventions},
          {"shield_time_share", m.shield_time_share}};
}

}  // namespace ft
