// SPDX-License-Identifier: Apache-2.0
#include "scorescatter/ContourLines.h"

namespace snapid::widgets {

std::vector<QLineF> contourSegments(const Eigen::MatrixXd& grid, double x0, double x1, double y0, double y1,
                                    double level) {
    std::vector<QLineF> segments;
    const Eigen::Index ny = grid.rows(), nx = grid.cols();
    if (nx < 2 || ny < 2) return segments;
    const double dx = (x1 - x0) / double(nx - 1), dy = (y1 - y0) / double(ny - 1);
    const auto crossing = [&](Eigen::Index r0, Eigen::Index c0, Eigen::Index r1, Eigen::Index c1) {
        const double a = grid(r0, c0) - level, b = grid(r1, c1) - level;
        const double f = a / (a - b); // a and b have opposite signs here
        return QPointF(x0 + (double(c0) + f * double(c1 - c0)) * dx, y0 + (double(r0) + f * double(r1 - r0)) * dy);
    };
    for (Eigen::Index r = 0; r + 1 < ny; ++r) {
        for (Eigen::Index c = 0; c + 1 < nx; ++c) {
            // Corners counter-clockwise from (r, c); edge k joins corner k and k + 1.
            const Eigen::Index cr[4] = {r, r, r + 1, r + 1};
            const Eigen::Index cc[4] = {c, c + 1, c + 1, c};
            QPointF points[4];
            int n = 0;
            for (int k = 0; k < 4; ++k) {
                const int j = (k + 1) % 4;
                const bool above0 = grid(cr[k], cc[k]) >= level, above1 = grid(cr[j], cc[j]) >= level;
                if (above0 != above1) points[n++] = crossing(cr[k], cc[k], cr[j], cc[j]);
            }
            if (n == 2) {
                segments.emplace_back(points[0], points[1]);
            } else if (n == 4) {
                // A saddle: pair the crossings by the value at the cell's centre.
                const double centre = 0.25 * (grid(r, c) + grid(r, c + 1) + grid(r + 1, c + 1) + grid(r + 1, c));
                const bool cornerAbove = grid(r, c) >= level;
                if ((centre >= level) == cornerAbove) {
                    segments.emplace_back(points[0], points[1]);
                    segments.emplace_back(points[2], points[3]);
                } else {
                    segments.emplace_back(points[0], points[3]);
                    segments.emplace_back(points[1], points[2]);
                }
            }
        }
    }
    return segments;
}

} // namespace snapid::widgets
