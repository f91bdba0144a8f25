// SPDX-License-Identifier: Apache-2.0
// Level lines of a function sampled on a regular grid (marching squares), for the SVM boundary
// (decision value 0) and its margins (+-1) in the score scatter.
#pragma once

#include <Eigen/Core>

#include <QLineF>

#include <vector>

namespace snapid::widgets {

/// Segments where `grid` (rows = y from y0 to y1, columns = x from x0 to x1, values at the grid
/// points) crosses `level`, in data coordinates, by linear interpolation along the cell edges.
std::vector<QLineF> contourSegments(const Eigen::MatrixXd& grid, double x0, double x1, double y0, double y1,
                                    double level);

} // namespace snapid::widgets
