// How close a frame is to a reference: PSNR over RGB, for the adaptive table's quality column.
#pragma once
#include <cstdint>
#include <vector>

namespace relevo::bench {

// Peak signal-to-noise ratio of two RGBA8 images of one size over their RGB channels, in dB;
// kIdenticalPsnrDb when they are equal (the CSV holds only finite numbers).
inline constexpr double kIdenticalPsnrDb = 100.0;
double psnrDb(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b);

}  // namespace relevo::bench
