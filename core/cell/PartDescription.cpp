// SPDX-License-Identifier: Apache-2.0
#include "cell/PartDescription.h"

#include "cell/CantileverSnapFit.h"
#include "method/Error.h"
#include "method/JsonField.h"

#include <cmath>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

namespace snapid::cell {

namespace {

constexpr const char* kFormat = "snapid-part";
constexpr int kVersion = 1;

[[noreturn]] void fail(const std::string& where, const std::string& field, const std::string& what) {
    throw snapid::DataError(snapid::formatMessage("json.field", {where, field, what}));
}

std::string shortNumber(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

void requirePositive(double v, const std::string& where, const std::string& field) {
    if (!(v > 0.0)) fail(where, field, snapid::formatMessage("json.positiveGot", {shortNumber(v)}));
}

void requireNonNegative(double v, const std::string& where, const std::string& field) {
    if (!(v >= 0.0)) fail(where, field, snapid::formatMessage("json.nonNegativeGot", {shortNumber(v)}));
}

void requireOpenRange(double v, double lo, double hi, const std::string& where,
                      const std::string& field) {
    if (!(v > lo && v < hi))
        fail(where, field, snapid::formatMessage("json.openRangeGot", {shortNumber(lo), shortNumber(hi), shortNumber(v)}));
}

double rad(double deg) { return deg * std::numbers::pi / 180.0; }

} // namespace

double PartDescription::hookStiffness_N_per_mm() const {
    return cantileverStiffness_N_per_mm(material.modulus_GPa * 1000.0, hook.width_mm,
                                        hook.thickness_mm, hook.beamLength_mm);
}

double PartDescription::hookDeflectionForce_N() const {
    return hookStiffness_N_per_mm() * hook.undercut_mm;
}

double PartDescription::hookRootStrainAtUndercut() const {
    return cantileverRootStrain(hook.thickness_mm, hook.undercut_mm, hook.beamLength_mm);
}

double PartDescription::nominalPeakMatingForce_N() const {
    return static_cast<double>(hooks.size()) * hookDeflectionForce_N() *
           matingForceRatio(material.friction, hook.entranceAngle_deg);
}

PartDescription PartDescription::fourHookBox() {
    PartDescription p;
    p.hooks = {{"+x+y", 20.0, 9.0, 0.0},
               {"+x-y", 20.0, -9.0, 0.0},
               {"-x+y", -20.0, 9.0, 180.0},
               {"-x-y", -20.0, -9.0, 180.0}};
    return p;
}

void validatePartDescription(const PartDescription& p, const std::string& where) {
    requirePositive(p.body.length_x_mm, where, "body.length_x_mm");
    requirePositive(p.body.width_y_mm, where, "body.width_y_mm");
    requirePositive(p.body.plugHeight_mm, where, "body.plugHeight_mm");
    requirePositive(p.body.seatDepth_mm, where, "body.seatDepth_mm");
    if (p.body.seatDepth_mm >= p.body.plugHeight_mm)
        fail(where, "body.seatDepth_mm", snapid::formatMessage("part.seatBelowPlug"));

    requirePositive(p.material.modulus_GPa, where, "material.modulus_GPa");
    if (!(p.material.friction >= 0.0 && p.material.friction < 1.5))
        fail(where, "material.friction", snapid::formatMessage("part.friction", {shortNumber(p.material.friction)}));
    requireOpenRange(p.material.permissibleStrain, 0.0, 1.0, where, "material.permissibleStrain");

    const HookGeometry& h = p.hook;
    requirePositive(h.beamLength_mm, where, "hook.beamLength_mm");
    requirePositive(h.thickness_mm, where, "hook.thickness_mm");
    requirePositive(h.width_mm, where, "hook.width_mm");
    requirePositive(h.undercut_mm, where, "hook.undercut_mm");
    requireNonNegative(h.leadInset_mm, where, "hook.leadInset_mm");
    requireOpenRange(h.entranceAngle_deg, 0.0, 90.0, where, "hook.entranceAngle_deg");
    requireOpenRange(h.returnAngle_deg, 0.0, 90.0, where, "hook.returnAngle_deg");
    requireNonNegative(h.crestLength_mm, where, "hook.crestLength_mm");
    requireNonNegative(h.tipBelowBody_mm, where, "hook.tipBelowBody_mm");
    requirePositive(h.maxDeflection_mm, where, "hook.maxDeflection_mm");
    if (h.maxDeflection_mm <= h.undercut_mm)
        fail(where, "hook.maxDeflection_mm", snapid::formatMessage("part.deflection"));
    if (p.material.friction * std::tan(rad(h.entranceAngle_deg)) >= 1.0)
        fail(where, "hook.entranceAngle_deg", snapid::formatMessage("part.selfLocks"));
    const double catchHeight_mm = (h.leadInset_mm + h.undercut_mm) / std::tan(rad(h.entranceAngle_deg)) +
                                  h.crestLength_mm +
                                  (h.leadInset_mm + h.undercut_mm) / std::tan(rad(h.returnAngle_deg));
    if (catchHeight_mm >= h.beamLength_mm)
        fail(where, "hook.beamLength_mm", snapid::formatMessage("part.catch", {shortNumber(catchHeight_mm)}));

    if (p.hooks.empty()) fail(where, "hooks", snapid::formatMessage("part.noHooks"));
    std::set<std::string> names;
    for (size_t i = 0; i < p.hooks.size(); ++i) {
        const std::string field = "hooks[" + std::to_string(i) + "]";
        if (p.hooks[i].name.empty()) fail(where, field + ".name", snapid::formatMessage("json.notEmpty"));
        if (!names.insert(p.hooks[i].name).second)
            fail(where, field + ".name", snapid::formatMessage("part.duplicateHook", {p.hooks[i].name}));
        if (!std::isfinite(p.hooks[i].x_mm) || !std::isfinite(p.hooks[i].y_mm) ||
            !std::isfinite(p.hooks[i].normal_deg))
            fail(where, field, snapid::formatMessage("part.hookFinite"));
    }

    const FemaleFixture& f = p.female;
    requirePositive(f.bodyClearance_mm, where, "female.bodyClearance_mm");
    requireNonNegative(f.bodyChamfer_mm, where, "female.bodyChamfer_mm");
    requireNonNegative(f.latchChamfer_mm, where, "female.latchChamfer_mm");
    requireOpenRange(f.chamferAngle_deg, 0.0, 90.0, where, "female.chamferAngle_deg");
    if (p.material.friction * std::tan(rad(f.chamferAngle_deg)) >= 1.0)
        fail(where, "female.chamferAngle_deg", snapid::formatMessage("part.selfLocks"));
    requirePositive(f.latchWallHeight_mm, where, "female.latchWallHeight_mm");
    requireNonNegative(f.notchClearance_mm, where, "female.notchClearance_mm");
    requireNonNegative(f.notchChamfer_mm, where, "female.notchChamfer_mm");
    requireOpenRange(f.ridgeSlope_deg, 0.0, 90.0, where, "female.ridgeSlope_deg");
    requireNonNegative(f.ridgeHeight_mm, where, "female.ridgeHeight_mm");
    requirePositive(f.rimStiffness_N_per_mm, where, "female.rimStiffness_N_per_mm");
    requirePositive(f.wallStiffness_N_per_mm, where, "female.wallStiffness_N_per_mm");
    requirePositive(f.seatStiffness_N_per_mm, where, "female.seatStiffness_N_per_mm");

    // The catch must clear the latch lip before the part's seat face lands on the rim, otherwise
    // the part could never snap in.
    const double lipDepth_mm = f.latchChamfer_mm / std::tan(rad(f.chamferAngle_deg)) + f.latchWallHeight_mm;
    const double releasedTipDepth_mm = lipDepth_mm + catchHeight_mm;
    if (p.body.seatDepth_mm + h.tipBelowBody_mm <= releasedTipDepth_mm)
        fail(where, "body.seatDepth_mm",
             snapid::formatMessage("part.seatsEarly", {shortNumber(releasedTipDepth_mm)}));

    requirePositive(p.sensorAbovePart_mm, where, "sensor.originAbovePart_mm");
}

PartDescription partDescriptionFromJson(const nlohmann::json& doc, const std::string& where) {
    const snapid::JsonField root(doc, where);
    root.requireFormat(kFormat, kVersion);

    PartDescription p;
    p.name = root.text("name");

    const snapid::JsonField body = root.object("body");
    p.body.length_x_mm = body.number("length_x_mm");
    p.body.width_y_mm = body.number("width_y_mm");
    p.body.plugHeight_mm = body.number("plugHeight_mm");
    p.body.seatDepth_mm = body.number("seatDepth_mm");

    const snapid::JsonField mat = root.object("material");
    p.material.name = mat.text("name");
    p.material.modulus_GPa = mat.number("modulus_GPa");
    p.material.friction = mat.number("friction");
    p.material.permissibleStrain = mat.number("permissibleStrain");

    const snapid::JsonField hook = root.object("hook");
    p.hook.beamLength_mm = hook.number("beamLength_mm");
    p.hook.thickness_mm = hook.number("thickness_mm");
    p.hook.width_mm = hook.number("width_mm");
    p.hook.undercut_mm = hook.number("undercut_mm");
    p.hook.leadInset_mm = hook.number("leadInset_mm");
    p.hook.entranceAngle_deg = hook.number("entranceAngle_deg");
    p.hook.returnAngle_deg = hook.number("returnAngle_deg");
    p.hook.crestLength_mm = hook.number("crestLength_mm");
    p.hook.tipBelowBody_mm = hook.number("tipBelowBody_mm");
    p.hook.maxDeflection_mm = hook.number("maxDeflection_mm");

    for (const snapid::JsonField& placement : root.member("hooks").elements()) {
        HookPlacement h;
        h.name = placement.text("name");
        h.x_mm = placement.number("x_mm");
        h.y_mm = placement.number("y_mm");
        h.normal_deg = placement.number("normal_deg");
        p.hooks.push_back(h);
    }

    const snapid::JsonField fem = root.object("female");
    p.female.bodyClearance_mm = fem.number("bodyClearance_mm");
    p.female.bodyChamfer_mm = fem.number("bodyChamfer_mm");
    p.female.latchChamfer_mm = fem.number("latchChamfer_mm");
    p.female.chamferAngle_deg = fem.number("chamferAngle_deg");
    p.female.latchWallHeight_mm = fem.number("latchWallHeight_mm");
    p.female.notchClearance_mm = fem.number("notchClearance_mm");
    p.female.notchChamfer_mm = fem.number("notchChamfer_mm");
    p.female.ridgeSlope_deg = fem.number("ridgeSlope_deg");
    p.female.ridgeHeight_mm = fem.number("ridgeHeight_mm");
    p.female.rimStiffness_N_per_mm = fem.number("rimStiffness_N_per_mm");
    p.female.wallStiffness_N_per_mm = fem.number("wallStiffness_N_per_mm");
    p.female.seatStiffness_N_per_mm = fem.number("seatStiffness_N_per_mm");

    const snapid::JsonField sensor = root.object("sensor");
    p.sensorAbovePart_mm = sensor.number("originAbovePart_mm");

    validatePartDescription(p, where);
    return p;
}

PartDescription loadPartDescription(const std::filesystem::path& file) {
    return partDescriptionFromJson(snapid::readJsonFile(file, snapid::formatMessage("file.partDescription")), file.string());
}

nlohmann::json partDescriptionJson(const PartDescription& p) {
    nlohmann::json hooks = nlohmann::json::array();
    for (const auto& h : p.hooks)
        hooks.push_back({{"name", h.name}, {"x_mm", h.x_mm}, {"y_mm", h.y_mm}, {"normal_deg", h.normal_deg}});
    return {
        {"format", kFormat},
        {"version", kVersion},
        {"name", p.name},
        {"body",
         {{"length_x_mm", p.body.length_x_mm},
          {"width_y_mm", p.body.width_y_mm},
          {"plugHeight_mm", p.body.plugHeight_mm},
          {"seatDepth_mm", p.body.seatDepth_mm}}},
        {"material",
         {{"name", p.material.name},
          {"modulus_GPa", p.material.modulus_GPa},
          {"friction", p.material.friction},
          {"permissibleStrain", p.material.permissibleStrain}}},
        {"hook",
         {{"beamLength_mm", p.hook.beamLength_mm},
          {"thickness_mm", p.hook.thickness_mm},
          {"width_mm", p.hook.width_mm},
          {"undercut_mm", p.hook.undercut_mm},
          {"leadInset_mm", p.hook.leadInset_mm},
          {"entranceAngle_deg", p.hook.entranceAngle_deg},
          {"returnAngle_deg", p.hook.returnAngle_deg},
          {"crestLength_mm", p.hook.crestLength_mm},
          {"tipBelowBody_mm", p.hook.tipBelowBody_mm},
          {"maxDeflection_mm", p.hook.maxDeflection_mm}}},
        {"hooks", hooks},
        {"female",
         {{"bodyClearance_mm", p.female.bodyClearance_mm},
          {"bodyChamfer_mm", p.female.bodyChamfer_mm},
          {"latchChamfer_mm", p.female.latchChamfer_mm},
          {"chamferAngle_deg", p.female.chamferAngle_deg},
          {"latchWallHeight_mm", p.female.latchWallHeight_mm},
          {"notchClearance_mm", p.female.notchClearance_mm},
          {"notchChamfer_mm", p.female.notchChamfer_mm},
          {"ridgeSlope_deg", p.female.ridgeSlope_deg},
          {"ridgeHeight_mm", p.female.ridgeHeight_mm},
          {"rimStiffness_N_per_mm", p.female.rimStiffness_N_per_mm},
          {"wallStiffness_N_per_mm", p.female.wallStiffness_N_per_mm},
          {"seatStiffness_N_per_mm", p.female.seatStiffness_N_per_mm}}},
        {"sensor", {{"originAbovePart_mm", p.sensorAbovePart_mm}}},
    };
}

} // namespace snapid::cell
