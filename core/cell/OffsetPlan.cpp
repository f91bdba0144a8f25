// SPDX-License-Identifier: Apache-2.0
#include "cell/OffsetPlan.h"

#include "cell/GaussianSource.h"
#include "method/Error.h"
#include "method/NumberText.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace snapid::cell {

namespace {

constexpr std::size_t kMaxCsvLineBytes = 4096;

std::vector<double> axis(double range, double step, const char* what) {
    if (!(step > 0.0) || !std::isfinite(step))
        throw std::invalid_argument(std::string("grid plan: ") + what + " step must be > 0");
    if (!(range >= 0.0) || !std::isfinite(range))
        throw std::invalid_argument(std::string("grid plan: ") + what + " range must be finite and >= 0");
    // Counted in double first: a huge range/step must not reach the int cast (undefined).
    const double half = std::floor(range / step + 1e-9);
    if (2.0 * half + 1.0 > double(kMaxPlanOffsets))
        throw std::invalid_argument(std::string("grid plan: ") + what + " range / step gives more than " +
                                    std::to_string(kMaxPlanOffsets) + " offsets");
    // k*step rather than accumulated sums, so 0.5-steps give exactly -2, -1.5, ... 2.
    const auto n = static_cast<int>(half);
    std::vector<double> values;
    for (int k = -n; k <= n; ++k) values.push_back(k * step);
    return values;
}

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return "";
    const auto e = s.find_last_not_of(" \t\r");
    return s.substr(b, e - b + 1);
}

std::vector<std::string> splitComma(const std::string& line) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, ',')) cells.push_back(trim(cell));
    if (!line.empty() && line.back() == ',') cells.push_back("");
    return cells;
}

} // namespace

std::vector<PoseOffset> gridOffsets(const GridPlanSettings& s) {
    const std::vector<double> xs = axis(s.rangeX_mm, s.stepX_mm, "x");
    const std::vector<double> thetas = axis(s.rangeTheta_deg, s.stepTheta_deg, "theta");
    if (xs.size() * thetas.size() > kMaxPlanOffsets)
        throw std::invalid_argument("grid plan: " + std::to_string(xs.size()) + " x " + std::to_string(thetas.size()) +
                                    " offsets, more than " + std::to_string(kMaxPlanOffsets));
    std::vector<PoseOffset> offsets;
    for (double dx : xs)
        for (double dth : thetas) {
            PoseOffset o;
            o.dx_mm = dx;
            o.dtheta_z_deg = dth;
            offsets.push_back(o);
        }
    return offsets;
}

std::vector<PoseOffset> randomOffsets(int count, double rangeX_mm, double rangeTheta_deg, std::uint64_t seed) {
    if (count < 1 || std::size_t(count) > kMaxPlanOffsets)
        throw std::invalid_argument("random plan: count must be in 1.." + std::to_string(kMaxPlanOffsets));
    if (!std::isfinite(rangeX_mm) || !std::isfinite(rangeTheta_deg))
        throw std::invalid_argument("random plan: ranges must be finite");
    if (!(rangeX_mm >= 0.0) || !(rangeTheta_deg >= 0.0)) throw std::invalid_argument("random plan: ranges must be >= 0");
    GaussianSource random(mixSeed(seed, 0x6f666673)); // "offs"
    std::vector<PoseOffset> offsets(static_cast<size_t>(count));
    for (auto& o : offsets) {
        o.dx_mm = random.uniform(-rangeX_mm, rangeX_mm);
        o.dtheta_z_deg = random.uniform(-rangeTheta_deg, rangeTheta_deg);
    }
    return offsets;
}

std::vector<PoseOffset> loadOffsetCsv(const std::filesystem::path& file) {
    const std::string name = file.string();
    std::ifstream in(file);
    if (!in) throw snapid::DataError(name + ": cannot open the offset list");
    const char* known[] = {"dx_mm", "dy_mm", "dtheta_x_deg", "dtheta_y_deg", "dtheta_z_deg"};
    std::vector<int> column; // per CSV column: index into `known`
    std::vector<PoseOffset> offsets;
    std::string line;
    int lineNo = 0;
    bool header = false;
    while (std::getline(in, line)) {
        ++lineNo;
        if (line.size() > kMaxCsvLineBytes)
            throw snapid::DataError(name + ":" + std::to_string(lineNo) + ": line longer than " +
                                    std::to_string(kMaxCsvLineBytes) + " bytes");
        const std::string text = trim(line);
        if (text.empty() || text[0] == '#') continue;
        const std::string where = name + ":" + std::to_string(lineNo) + ": ";
        const auto cells = splitComma(text);
        if (!header) {
            for (const auto& c : cells) {
                int k = -1;
                for (int i = 0; i < 5; ++i)
                    if (c == known[i]) k = i;
                if (k < 0)
                    throw snapid::DataError(where + "unknown column '" + c +
                                            "' (the header names dx_mm and dtheta_z_deg, optionally dy_mm, dtheta_x_deg, dtheta_y_deg)");
                for (int used : column)
                    if (used == k) throw snapid::DataError(where + "column '" + c + "' appears twice");
                column.push_back(k);
            }
            bool hasDx = false, hasDth = false;
            for (int k : column) hasDx |= k == 0, hasDth |= k == 4;
            if (!hasDx || !hasDth) throw snapid::DataError(where + "the header must name dx_mm and dtheta_z_deg");
            header = true;
            continue;
        }
        if (cells.size() != column.size())
            throw snapid::DataError(where + "expected " + std::to_string(column.size()) + " values, got " +
                                    std::to_string(cells.size()));
        double values[5] = {0, 0, 0, 0, 0};
        for (size_t i = 0; i < cells.size(); ++i) {
            const auto v = snapid::parseNumberText(cells[i]); // '.' whatever the locale
            if (!v) throw snapid::DataError(where + known[column[i]] + ": '" + cells[i] + "' is not a number");
            values[column[i]] = *v;
        }
        if (offsets.size() == kMaxPlanOffsets)
            throw snapid::DataError(where + "more than " + std::to_string(kMaxPlanOffsets) + " offsets");
        PoseOffset o;
        o.dx_mm = values[0];
        o.dy_mm = values[1];
        o.dtheta_x_deg = values[2];
        o.dtheta_y_deg = values[3];
        o.dtheta_z_deg = values[4];
        offsets.push_back(o);
    }
    if (!header) throw snapid::DataError(name + ": no header line (expected dx_mm,dtheta_z_deg)");
    if (offsets.empty()) throw snapid::DataError(name + ": lists no offsets");
    return offsets;
}

} // namespace snapid::cell
