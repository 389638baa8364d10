// What each command does once its arguments are parsed. Each returns the
// process exit status; errors are thrown (main.cpp reports them).
#pragma once

#include "cli.h"

namespace illum {

int runRender(const RenderCommand& command);
int runDevices(const DevicesCommand& command);

}  // namespace illum
