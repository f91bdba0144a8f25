// SPDX-License-Identifier: Apache-2.0
// The male snap-fit part, its hooks and the female fixture: geometry, material, sensor placement.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace snapid::cell {

/// Where one hook sits on the male part. Part frame: origin at the centre of the part's bottom
/// face, x and y as the task frame, z along the insertion direction (down).
struct HookPlacement {
    std::string name;
    double x_mm = 0.0;          ///< where the catch meets the female latch wall (centred part)
    double y_mm = 0.0;
    double normal_deg = 0.0;    ///< outward normal of the catch in the xy plane, from +x
};

/// The cantilever hook, the same for all hooks.
struct HookGeometry {
    double beamLength_mm = 10.0;      ///< L
    double thickness_mm = 1.5;        ///< h, at the root
    double width_mm = 5.0;            ///< b
    double undercut_mm = 0.8;         ///< y: deflection needed to pass the latch lip (centred)
    double leadInset_mm = 0.2;        ///< how far inside the latch wall the catch's leading edge starts
    double entranceAngle_deg = 30.0;  ///< alpha, lead face from the insertion axis
    double returnAngle_deg = 60.0;    ///< alpha', return face from the insertion axis
    double crestLength_mm = 0.15;     ///< flat top of the catch between the two faces
    double tipBelowBody_mm = 1.0;     ///< the hook tips hang this far below the part's bottom face
    double maxDeflection_mm = 2.0;    ///< the arm bottoms out (rigid) beyond this
};

struct PartMaterial {
    std::string name = "ABS";
    double modulus_GPa = 2.0;         ///< secant modulus E_s
    double friction = 0.5;            ///< mu, part on fixture
    double permissibleStrain = 0.06;  ///< eps_pm, for the strain check only
};

/// The male part's body: a rectangular plug that enters the female opening.
struct PartBody {
    double length_x_mm = 39.0;
    double width_y_mm = 30.0;
    double plugHeight_mm = 8.0;       ///< height of the plug walls above the bottom face
    double seatDepth_mm = 3.4;        ///< depth of the bottom face below the rim when seated
};

/// The female part in the vise: the opening for the plug, one latch (notch + window) per hook.
struct FemaleFixture {
    double bodyClearance_mm = 0.8;        ///< plug wall to opening wall, each side, centred (the hooks locate)
    double bodyChamfer_mm = 1.5;          ///< lead-in chamfer of the opening (horizontal width)
    double latchChamfer_mm = 0.6;         ///< lead-in chamfer on the latch wall the catch rides on
    double chamferAngle_deg = 45.0;       ///< all chamfers, from the insertion axis
    double latchWallHeight_mm = 1.3;      ///< vertical latch wall between chamfer and window (the lip)
    double notchClearance_mm = 0.08;      ///< hook side to notch side, each side, centred
    double notchChamfer_mm = 0.2;         ///< lead-in chamfer on the notch sides
    double ridgeSlope_deg = 25.0;         ///< outer side of the latch/notch ridges, from the insertion axis
    double ridgeHeight_mm = 2.0;          ///< depth of the floor beyond the ridges (the hard stop of a jam)
    double rimStiffness_N_per_mm = 400.0; ///< contact stiffness of a hook or corner on the rim
    double wallStiffness_N_per_mm = 300.0;///< contact stiffness of plug wall / notch side contacts
    double seatStiffness_N_per_mm = 600.0;///< contact stiffness of each seat corner
};

struct PartDescription {
    std::string name = "four-hook ABS box";
    PartBody body;
    PartMaterial material;
    HookGeometry hook;
    std::vector<HookPlacement> hooks;
    FemaleFixture female;
    double sensorAbovePart_mm = 170.0; ///< FT300 origin above the part's bottom face

    /// k = E b h^3 / (4 L^3).
    double hookStiffness_N_per_mm() const;
    /// Transverse force P at the undercut deflection, P = k y.
    double hookDeflectionForce_N() const;
    /// Root strain at the undercut, 1.5 h y / L^2.
    double hookRootStrainAtUndercut() const;
    /// Axial force of all hooks at the end of the lead face, sum of P (mu + tan a)/(1 - mu tan a).
    double nominalPeakMatingForce_N() const;

    /// The default part: four hooks on the short (+-x) faces of a 39 x 30 mm ABS box
    /// (the same values as resources/parts/four-hook-box.json).
    static PartDescription fourHookBox();
};

/// Reads a part description JSON file. Every field is required and checked; a missing, mistyped or
/// out-of-range field throws snapid::DataError naming the file and the field.
PartDescription loadPartDescription(const std::filesystem::path& file);

/// Parses and validates a part description document; `where` prefixes error messages.
PartDescription partDescriptionFromJson(const nlohmann::json& document, const std::string& where);

/// The JSON document of a part description (the format the loader reads).
nlohmann::json partDescriptionJson(const PartDescription& part);

/// Checks ranges and consistency; throws snapid::DataError "WHERE: F: what".
void validatePartDescription(const PartDescription& part, const std::string& where);

} // namespace snapid::cell
