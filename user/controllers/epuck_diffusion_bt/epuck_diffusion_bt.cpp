#include "user/controllers/epuck_diffusion_bt/epuck_diffusion_bt.h"

SWARMANOID_REGISTER_CONTROLLER(swarmanoid::user::EPuckDiffusionBT,
                               {.name = "epuck_diffusion_bt_controller",
                                .short_description = "Diffusion for the e-puck: straight ahead, turning away from "
                                                     "what its IR sensors see (behavior controller)",
                                .long_description =
                                    "A behavior controller on CCI_EPuckState whose root behavior, epuck_diffusion, is "
                                    "a two-state machine (diffuse, avoid) that shows its state on the LED ring.",
                                .author = "swarmanoid",
                                .parameters = swarmanoid::user::EPuckDiffusionBT::DeclaredParameters()})
