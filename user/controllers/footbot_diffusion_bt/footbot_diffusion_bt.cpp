#include "user/controllers/footbot_diffusion_bt/footbot_diffusion_bt.h"

// Open parameters: root_behavior may pick a behavior with parameters of its own; the controller
// checks <params> against its root behavior's declaration itself.
SWARMANOID_REGISTER_CONTROLLER(swarmanoid::user::FootBotDiffusionBT,
                               {.name = "footbot_diffusion_bt_controller",
                                .short_description = "Random walk with obstacle avoidance (behavior controller)",
                                .long_description =
                                    "Diffusion built from the behavior repository: random_walk "
                                    "then obstacle_avoidance, in sequence. root_behavior selects "
                                    "another repository behavior.",
                                .author = "swarmanoid",
                                .parameters = swarmanoid::user::FootBotDiffusionBT::DeclaredParameters(),
                                .open_parameters = true})
