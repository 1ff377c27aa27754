// PSNR of two frames.
#include "app/bench/image_fidelity.h"

#include <algorithm>
#include <cmath>

namespace relevo::bench {

double psnrDb(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
    const std::size_t n = std::min(a.size(), b.size()) / 4 * 4;
    double squared = 0.0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (i % 4 == 3) continue;  // alpha
        const double d = double(a[i]) - double(b[i]);
        squared += d * d;
        ++count;
    }
    if (count == 0 || squared == 0.0) return kIdenticalPsnrDb;
    const double mse = squared / double(count);
    return std::min(10.0 * std::log10(255.0 * 255.0 / mse), kIdenticalPsnrDb);
}

}  // namespace relevo::bench
