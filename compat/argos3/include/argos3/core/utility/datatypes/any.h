#pragma once
// CAny and any_cast: the values of the space's entity maps (CSpace::TMapPerType), which hold
// each entity as a pointer to its own class: any_cast<CFootBotEntity*>(it->second).
#include <any>

namespace argos {

using CAny = std::any;
using std::any_cast;
using CBadAnyCastException = std::bad_any_cast;

}  // namespace argos
