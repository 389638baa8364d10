// What the test's X server (DISPLAY) holds in a window: the pixels a user
// would see, for the demo tests that check what reaches the screen.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace illum::test {

// The RGB pixels of the one viewable top-level window of width x height on
// DISPLAY, row by row; false with `why` set where there is none.
bool grabWindow(uint32_t width, uint32_t height, std::vector<unsigned char>& rgb, std::string& why);

}  // namespace illum::test
