// SPDX-License-Identifier: Apache-2.0
#include "cell/SettingsJson.h"

namespace snapid::cell {

namespace {

using nlohmann::json;

#define SNAPID_PROCEDURE_NUMBERS(X)                                                              \
    X(approachSpeed_mm_s) X(approachAccel_mm_s2) X(settle_s) X(assemblyTravel_mm)                \
    X(assemblySpeed_mm_s) X(assemblyAccel_mm_s2) X(assemblyStop_s) X(probeBackoff_mm)            \
    X(probeTravel_mm) X(probeSpeed_mm_s) X(probeAccel_mm_s2) X(probeRecord_s) X(recordMargin_s)  \
    X(completionTravel_mm) X(forceLimit_N)

double readNumber(const JsonField& f, const char* key, double fallback, bool requireAll) {
    return requireAll ? f.number(key) : f.number(key, fallback);
}

} // namespace

json procedureSettingsJson(const TrialProcedureSettings& s) {
    json j;
    j["probing"] = s.probing;
#define SNAPID_WRITE(f) j[#f] = s.f;
    SNAPID_PROCEDURE_NUMBERS(SNAPID_WRITE)
#undef SNAPID_WRITE
    j["completionStart"] = s.completionStart == CompletionStart::StartPose ? "start-pose" : "probe-pose";
    j["deadZone_dx_mm"] = s.deadZone.dx_mm;
    j["deadZone_dtheta_z_deg"] = s.deadZone.dtheta_z_deg;
    j["backoffAxialStiffness_N_per_mm"] = s.backoffAxialStiffness_N_per_mm;
    j["maxBackoffCompensation_mm"] = s.maxBackoffCompensation_mm;
    return j;
}

TrialProcedureSettings procedureSettingsFromJson(JsonField f, const TrialProcedureSettings& defaults,
                                                 bool requireAll) {
    TrialProcedureSettings s = defaults;
    s.probing = requireAll ? f.boolean("probing") : f.boolean("probing", defaults.probing);
#define SNAPID_READ(field) s.field = readNumber(f, #field, defaults.field, requireAll);
    SNAPID_PROCEDURE_NUMBERS(SNAPID_READ)
#undef SNAPID_READ
    if (requireAll || f.has("completionStart")) {
        const std::string start = f.text("completionStart");
        if (start == "start-pose") s.completionStart = CompletionStart::StartPose;
        else if (start == "probe-pose") s.completionStart = CompletionStart::ProbePose;
        else f.fail("completionStart", formatMessage("procedure.completionStart", {start}));
    }
    s.deadZone.dx_mm = readNumber(f, "deadZone_dx_mm", defaults.deadZone.dx_mm, requireAll);
    s.deadZone.dtheta_z_deg = readNumber(f, "deadZone_dtheta_z_deg", defaults.deadZone.dtheta_z_deg, requireAll);
    // Added after the first campaigns were written: optional even there (absent = off, as then).
    s.backoffAxialStiffness_N_per_mm = f.number("backoffAxialStiffness_N_per_mm", defaults.backoffAxialStiffness_N_per_mm);
    s.maxBackoffCompensation_mm = f.number("maxBackoffCompensation_mm", defaults.maxBackoffCompensation_mm);
    if (s.backoffAxialStiffness_N_per_mm < 0.0) f.fail("backoffAxialStiffness_N_per_mm", formatMessage("procedure.nonNegativeOff"));
    if (s.maxBackoffCompensation_mm < 0.0) f.fail("maxBackoffCompensation_mm", formatMessage("json.nonNegative"));
    f.rejectUnknownKeys();
    return s;
}

json safetyLimitsJson(const SafetyLimits& s) {
    json j;
    for (const SafetyLimitSpec& spec : safetyLimitSpecs()) {
        if (spec.number) j[spec.key] = s.*spec.number;
        else j[spec.key] = s.*spec.count;
    }
    return j;
}

// Each limit as safetyLimitSpecs() describes it: its key, and a value inside its range.
SafetyLimits safetyLimitsFromJson(JsonField f, const SafetyLimits& defaults, bool requireAll) {
    SafetyLimits s = defaults;
    for (const SafetyLimitSpec& spec : safetyLimitSpecs()) {
        const double fallback = safetyLimitValue(defaults, spec);
        const double value = spec.number ? readNumber(f, spec.key, fallback, requireAll)
                                         : (requireAll ? f.integer(spec.key) : f.integer(spec.key, static_cast<int>(fallback)));
        const std::string problem = safetyLimitProblem(spec, value);
        if (!problem.empty()) f.fail(spec.key, problem);
        setSafetyLimitValue(s, spec, value);
    }
    f.rejectUnknownKeys();
    return s;
}

} // namespace snapid::cell
