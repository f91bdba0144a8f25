// SPDX-License-Identifier: Apache-2.0
// dataset.json (formats.md "Reading dataset.json"): loadDataset on a folder holding the input as
// dataset.json and the phase files the seeds name (trials/t1_assembly.csv, trials/t1_probe_px.csv,
// trials/t1_probe_nx.csv), so the trial rules behind the JSON are reached too. A dataset that loads
// is saved and loaded again, and must keep its digest.
#include "FuzzSupport.h"

#include "method/Dataset.h"
#include "method/Error.h"

#include <cstdlib>

namespace {
const char* kPhaseCsv = "t,fx,fy,fz,tx,ty,tz\n0,0,0,-1,0,0,0\n0.01,0.5,0,-2,0.01,0,0\n0.02,1,0,-3,0.02,0,0\n";
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace snapid;
    const auto folder = fuzz::scratchFolder() / "dataset";
    static const bool prepared = [&] {
        for (const char* phase : {"assembly", "probe_px", "probe_nx"})
            fuzz::writeFile(folder / "trials" / (std::string("t1_") + phase + ".csv"), kPhaseCsv);
        return true;
    }();
    (void)prepared;
    fuzz::writeFile(folder / "dataset.json", fuzz::text(data, size));
    Dataset dataset;
    try {
        dataset = loadDataset(folder);
    } catch (const DataError&) {
        return 0;
    }
    const auto copy = fuzz::scratchFolder() / "saved";
    saveDataset(dataset, copy);
    if (datasetDigest(loadDataset(copy)) != datasetDigest(dataset)) std::abort();
    return 0;
}
