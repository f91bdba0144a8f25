// SPDX-License-Identifier: Apache-2.0
#include "cell/PartDescription.h"

#include "cell/CantileverSnapFit.h"
#include "method/Error.h"
#include "method/JsonFields.h"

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
    throw snapid::DataError(where + ": field " + field + ": " + what);
}

std::string shortNumber(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

const nlohmann::json& member(const nlohmann::json& object, const std::string& key,
                             const std::string& where, const std::string& path) {
    if (!object.is_object()) fail(where, path, "must be an object");
    const auto it = object.find(key);
    if (it == object.end()) fail(where, path.empty() ? key : path + "." + key, "is missing");
    return *it;
}

double number(const nlohmann::json& object, const std::string& key, const std::string& where,
              const std::string& path) {
    const std::string field = path.empty() ? key : path + "." + key;
    const auto& v = member(object, key, where, path);
    if (!v.is_number()) fail(where, field, "must be a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(where, field, "must be finite");
    return d;
}

std::string text(const nlohmann::json& object, const std::string& key, const std::string& where,
                 const std::string& path) {
    const std::string field = path.empty() ? key : path + "." + key;
    const auto& v = member(object, key, where, path);
    if (!v.is_string()) fail(where, field, "must be a string");
    return v.get<std::string>();
}

void requirePositive(double v, const std::string& where, const std::string& field) {
    if (!(v > 0.0)) fail(where, field, "must be > 0 (got " + shortNumber(v) + ")");
}

void requireNonNegative(double v, const std::string& where, const std::string& field) {
    if (!(v >= 0.0)) fail(where, field, "must be >= 0 (got " + shortNumber(v) + ")");
}

void requireOpenRange(double v, double lo, double hi, const std::string& where,
                      const std::string& field) {
    if (!(v > lo && v < hi))
        fail(where, field, "must be in (" + shortNumber(lo) + ", " + shortNumber(hi) + ") (got " +
                               shortNumber(v) + ")");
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
        fail(where, "body.seatDepth_mm", "must be below body.plugHeight_mm");

    requirePositive(p.material.modulus_GPa, where, "material.modulus_GPa");
    if (!(p.material.friction >= 0.0 && p.material.friction < 1.5))
        fail(where, "material.friction", "must be in [0, 1.5) (got " + shortNumber(p.material.friction) + ")");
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
        fail(where, "hook.maxDeflection_mm", "must exceed hook.undercut_mm");
    if (p.material.friction * std::tan(rad(h.entranceAngle_deg)) >= 1.0)
        fail(where, "hook.entranceAngle_deg", "self-locks with material.friction (mu tan a >= 1)");
    const double catchHeight_mm = (h.leadInset_mm + h.undercut_mm) / std::tan(rad(h.entranceAngle_deg)) +
                                  h.crestLength_mm +
                                  (h.leadInset_mm + h.undercut_mm) / std::tan(rad(h.returnAngle_deg));
    if (catchHeight_mm >= h.beamLength_mm)
        fail(where, "hook.beamLength_mm", "is shorter than the catch (" + shortNumber(catchHeight_mm) + " mm)");

    if (p.hooks.empty()) fail(where, "hooks", "must list at least one hook");
    std::set<std::string> names;
    for (size_t i = 0; i < p.hooks.size(); ++i) {
        const std::string field = "hooks[" + std::to_string(i) + "]";
        if (p.hooks[i].name.empty()) fail(where, field + ".name", "must not be empty");
        if (!names.insert(p.hooks[i].name).second)
            fail(where, field + ".name", "duplicate hook name '" + p.hooks[i].name + "'");
        if (!std::isfinite(p.hooks[i].x_mm) || !std::isfinite(p.hooks[i].y_mm) ||
            !std::isfinite(p.hooks[i].normal_deg))
            fail(where, field, "position and normal must be finite");
    }

    const FemaleFixture& f = p.female;
    requirePositive(f.bodyClearance_mm, where, "female.bodyClearance_mm");
    requireNonNegative(f.bodyChamfer_mm, where, "female.bodyChamfer_mm");
    requireNonNegative(f.latchChamfer_mm, where, "female.latchChamfer_mm");
    requireOpenRange(f.chamferAngle_deg, 0.0, 90.0, where, "female.chamferAngle_deg");
    if (p.material.friction * std::tan(rad(f.chamferAngle_deg)) >= 1.0)
        fail(where, "female.chamferAngle_deg", "self-locks with material.friction (mu tan a >= 1)");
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
             "the part seats before the hooks clear the latch lip (tips must reach " +
                 shortNumber(releasedTipDepth_mm) + " mm below the rim)");

    requirePositive(p.sensorAbovePart_mm, where, "sensor.originAbovePart_mm");
}

PartDescription partDescriptionFromJson(const nlohmann::json& doc, const std::string& where) {
    if (!doc.is_object()) throw snapid::DataError(where + ": the document must be a JSON object");
    if (text(doc, "format", where, "") != kFormat)
        fail(where, "format", std::string("must be \"") + kFormat + "\"");
    const auto& version = member(doc, "version", where, "");
    if (!version.is_number_integer() || version.get<int>() != kVersion)
        fail(where, "version", "must be " + std::to_string(kVersion));

    PartDescription p;
    p.name = text(doc, "name", where, "");

    const auto& body = member(doc, "body", where, "");
    p.body.length_x_mm = number(body, "length_x_mm", where, "body");
    p.body.width_y_mm = number(body, "width_y_mm", where, "body");
    p.body.plugHeight_mm = number(body, "plugHeight_mm", where, "body");
    p.body.seatDepth_mm = number(body, "seatDepth_mm", where, "body");

    const auto& mat = member(doc, "material", where, "");
    p.material.name = text(mat, "name", where, "material");
    p.material.modulus_GPa = number(mat, "modulus_GPa", where, "material");
    p.material.friction = number(mat, "friction", where, "material");
    p.material.permissibleStrain = number(mat, "permissibleStrain", where, "material");

    const auto& hook = member(doc, "hook", where, "");
    p.hook.beamLength_mm = number(hook, "beamLength_mm", where, "hook");
    p.hook.thickness_mm = number(hook, "thickness_mm", where, "hook");
    p.hook.width_mm = number(hook, "width_mm", where, "hook");
    p.hook.undercut_mm = number(hook, "undercut_mm", where, "hook");
    p.hook.leadInset_mm = number(hook, "leadInset_mm", where, "hook");
    p.hook.entranceAngle_deg = number(hook, "entranceAngle_deg", where, "hook");
    p.hook.returnAngle_deg = number(hook, "returnAngle_deg", where, "hook");
    p.hook.crestLength_mm = number(hook, "crestLength_mm", where, "hook");
    p.hook.tipBelowBody_mm = number(hook, "tipBelowBody_mm", where, "hook");
    p.hook.maxDeflection_mm = number(hook, "maxDeflection_mm", where, "hook");

    const auto& hooks = member(doc, "hooks", where, "");
    if (!hooks.is_array()) fail(where, "hooks", "must be an array");
    for (size_t i = 0; i < hooks.size(); ++i) {
        const std::string path = "hooks[" + std::to_string(i) + "]";
        HookPlacement h;
        h.name = text(hooks[i], "name", where, path);
        h.x_mm = number(hooks[i], "x_mm", where, path);
        h.y_mm = number(hooks[i], "y_mm", where, path);
        h.normal_deg = number(hooks[i], "normal_deg", where, path);
        p.hooks.push_back(h);
    }

    const auto& fem = member(doc, "female", where, "");
    p.female.bodyClearance_mm = number(fem, "bodyClearance_mm", where, "female");
    p.female.bodyChamfer_mm = number(fem, "bodyChamfer_mm", where, "female");
    p.female.latchChamfer_mm = number(fem, "latchChamfer_mm", where, "female");
    p.female.chamferAngle_deg = number(fem, "chamferAngle_deg", where, "female");
    p.female.latchWallHeight_mm = number(fem, "latchWallHeight_mm", where, "female");
    p.female.notchClearance_mm = number(fem, "notchClearance_mm", where, "female");
    p.female.notchChamfer_mm = number(fem, "notchChamfer_mm", where, "female");
    p.female.ridgeSlope_deg = number(fem, "ridgeSlope_deg", where, "female");
    p.female.ridgeHeight_mm = number(fem, "ridgeHeight_mm", where, "female");
    p.female.rimStiffness_N_per_mm = number(fem, "rimStiffness_N_per_mm", where, "female");
    p.female.wallStiffness_N_per_mm = number(fem, "wallStiffness_N_per_mm", where, "female");
    p.female.seatStiffness_N_per_mm = number(fem, "seatStiffness_N_per_mm", where, "female");

    const auto& sensor = member(doc, "sensor", where, "");
    p.sensorAbovePart_mm = number(sensor, "originAbovePart_mm", where, "sensor");

    validatePartDescription(p, where);
    return p;
}

PartDescription loadPartDescription(const std::filesystem::path& file) {
    return partDescriptionFromJson(snapid::readJsonFile(file, "the part description"), file.string());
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
