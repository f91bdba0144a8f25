// SPDX-License-Identifier: Apache-2.0
// What the dataset suites (tst_dataset_*) share: the good fixture and its pinned digest, file
// helpers, bit-exact profile comparison and made-up trials and datasets.
#pragma once

#include "FileText.h"

#include "method/Dataset.h"
#include "method/Error.h"

#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

// QCOMPARE cannot print nlohmann::json (it converts to anything); compare and show both dumps.
#define COMPARE_JSON(actual, expected)                                                            \
    QVERIFY2(json(actual) == json(expected),                                                      \
             qPrintable(QString::fromStdString(json(actual).dump() + "\n   != " + json(expected).dump())))

namespace snapid::dataset_test {

namespace fs = std::filesystem;
using json = nlohmann::json;

inline const fs::path kGoodFixture = fs::path(SNAPID_TEST_DATA) / "dataset_good";
// tests/method/data/dataset_digest.py dataset_good: the canonical form computed independently.
// Pinned: model metadata stores digests, so this value must never change.
inline const char* const kGoodFixtureDigest = "1a4c76d8ea1c350e6af25b220199ebf9c0e2ad66a5ffedf3f3b14a2bc2075b87";

using testing::readAll;
using testing::writeText;

inline fs::path copyOfFixture(const QTemporaryDir& dir, const std::string& name = "ds") {
    const fs::path copy = fs::path(dir.path().toStdString()) / name;
    fs::copy(kGoodFixture, copy, fs::copy_options::recursive);
    return copy;
}

inline std::string loadError(const fs::path& folder) {
    try {
        loadDataset(folder);
    } catch (const DataError& error) {
        return error.what();
    }
    return "(no error)";
}

bool sameBits(double a, double b) { return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b); }

inline bool sameProfile(const Profile& a, const Profile& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i) {
        if (!sameBits(a.t[i], b.t[i])) return false;
        for (int c = 0; c < kChannelCount; ++c)
            if (!sameBits(a.channels[size_t(c)][i], b.channels[size_t(c)][i])) return false;
    }
    return true;
}

/// A smooth made-up profile of n samples at ~100 Hz with jitter; `seed` makes it unique.
inline Profile makeProfile(size_t n, unsigned seed) {
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<double> jitter(0.0095, 0.0105);
    std::normal_distribution<double> noise(0.0, 0.05);
    Profile profile;
    double t = 0.0;
    for (size_t i = 0; i < n; ++i) {
        profile.t.push_back(t);
        for (int c = 0; c < kChannelCount; ++c)
            profile.channels[size_t(c)].push_back(std::sin(t * (c + 1) + seed) * (c < 3 ? 10.0 : 0.1) + noise(random));
        t += jitter(random);
    }
    return profile;
}

inline Trial makeTrial(const std::string& id, unsigned seed, size_t samples, bool probes = true) {
    Trial trial;
    trial.id = id;
    trial.offset = Offset{0.25 * int(seed % 7) - 0.75, 0.5 * int(seed % 5) - 1.0};
    trial.state = int(seed % 9) + 1;
    trial.outcome = seed % 2 ? "success" : "failure";
    trial.phases[Phase::Assembly] = makeProfile(samples, seed);
    if (probes) {
        trial.phases[Phase::ProbePx] = makeProfile(samples / 3 + 2, seed * 31 + 1);
        trial.phases[Phase::ProbeNx] = makeProfile(samples / 3 + 2, seed * 31 + 2);
    }
    return trial;
}

inline Dataset makeDataset(const std::string& name, int trials, size_t samples, unsigned seed) {
    Dataset dataset;
    dataset.name = name;
    dataset.created = "2026-12-14T10:00:00Z";
    for (int i = 0; i < trials; ++i) {
        char id[16];
        std::snprintf(id, sizeof id, "p%03d", i + 1);
        dataset.trials.push_back(makeTrial(id, seed + unsigned(i), samples));
    }
    return dataset;
}

/// Entries of `folder`'s parent other than hidden temporaries.
inline std::vector<std::string> visibleSiblings(const fs::path& folder) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(folder.parent_path()))
        if (!entry.path().filename().string().starts_with(".")) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

inline size_t entryCount(const fs::path& directory) {
    return size_t(std::distance(fs::directory_iterator(directory), fs::directory_iterator()));
}

} // namespace snapid::dataset_test
