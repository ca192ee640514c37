// The summaries timings are reported with.
#pragma once

#include <vector>

namespace raycast {

double average(const std::vector<double>& values);  // 0 for no values
double median(std::vector<double> values);          // 0 for no values; the mean of the middle two for an even count

}  // namespace raycast
