#include "autonomy_process/local_planner/behavior.h"

namespace helmsman {

const char* to_string(Role r) {
  switch (r) {
    case Role::none: return "none";
    case Role::give_way: return "give_way";
    case Role::stand_on: return "stand_on";
  }
  return "unknown";
}

}  // namespace helmsman
