// The summary statistics of a sweep's repeated measurements (timings over runs, errors over
// random seeds). Private to weave_compare.
#pragma once

#include <vector>

namespace weave::compare {

double median(std::vector<double> values);      // of a non-empty list
double mean(const std::vector<double>& values); // of a non-empty list
// Sample standard deviation (n - 1): the spread of one seed's result around the mean; 0 for
// fewer than 2 values.
double standardDeviation(const std::vector<double>& values);

} // namespace weave::compare
