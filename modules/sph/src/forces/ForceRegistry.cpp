// THE registration table of non-pressure forces: method name -> creator.
// To add a method: put it in its own file in this directory (CMake globs it),
// declare its creator below and add one row to the table.
#include <sstream>
#include <stdexcept>

#include "minnaert/sph/Force.h"
#include "minnaert/sph/twophase/Buoyancy_Thesis.h"         // two-phase
#include "minnaert/sph/twophase/SurfaceTension_Thesis.h"  // two-phase

namespace mn::sph {

// Creators (defined in their own files).
std::unique_ptr<Force> makeGravity(const ForceParameters&);
std::unique_ptr<Force> makeViscosityThesis(const ForceParameters&);
std::unique_ptr<Force> makeViscosityXsph(const ForceParameters&);

const std::vector<ForceMethod>& forceMethods() {
    static const std::vector<ForceMethod> table = {
        {"gravity", &makeGravity, "a = g on every particle"},
        {"viscosity", &makeViscosityThesis, "thesis 3.13, physical sign, averaged phase viscosities"},
        {"xsph", &makeViscosityXsph, "XSPH velocity smoothing (Monaghan 1989), same-phase pairs"},
        {"surfaceTension", &twophase::makeSurfaceTensionThesis, "thesis 3.14-3.18 colour-field surface tension"},
        {"buoyancy", &twophase::makeBuoyancyThesis, "thesis 3.21 buoyancy on air particles (points up)"},
    };
    return table;
}

std::vector<std::string> forceMethodNames() {
    std::vector<std::string> names;
    for (const ForceMethod& m : forceMethods()) names.push_back(m.name);
    return names;
}

std::unique_ptr<Force> makeForce(const ForceSpec& spec) {
    for (const ForceMethod& m : forceMethods())
        if (spec.method == m.name) return m.create(spec.parameters);
    std::ostringstream s;
    s << "sph: unknown force method '" << spec.method << "'; valid methods are";
    for (const ForceMethod& m : forceMethods()) s << " " << m.name;
    throw std::invalid_argument(s.str());
}

}  // namespace mn::sph
