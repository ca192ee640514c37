// The summaries the benchmark reports.
#pragma once

#include <vector>

namespace raycast {

double median(std::vector<double> values);  // 0 for no values; the mean of the middle two for an even count

}  // namespace raycast
