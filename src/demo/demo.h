// `illum demo`: the scene in a window, changed live (keys, mouse, panel).
#pragma once

#include "demo_command.h"

namespace illum {

int runDemo(const DemoCommand& command);

}  // namespace illum
