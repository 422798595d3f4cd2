#pragma once
// ARGoS3's LED entities: here the light (CLightEntity) stands for its own LED.
#include <argos3/plugins/simulator/entities/light_entity.h>
