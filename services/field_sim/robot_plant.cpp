#include "field_sim/robot_plant.hpp"

#include "field_sim/identified_plant.hpp"
#include "field_sim/motor_plant.hpp"

namespace omni::field_sim {

std::unique_ptr<RobotPlant> makePlant(const PlantConfig& config, const core::RobotGeometry& geometry,
                                      const Pose2& pose, double dt) {
  if (config.kind == PlantKind::kIdentified) {
    return std::make_unique<IdentifiedPlant>(geometry, pose, dt);
  }
  const MotorGains gains =
      config.gains ? *config.gains
                   : motorGainsForPoles(geometry, config.dynamics, config.translation_pole,
                                        config.integral_pole);
  return std::make_unique<MotorDrivenPlant>(geometry, config.dynamics, gains, config.stall_torque,
                                            pose, dt);
}

}  // namespace omni::field_sim
