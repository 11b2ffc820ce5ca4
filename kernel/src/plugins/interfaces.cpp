// Out-of-line virtual destructors: the key functions that give each plugin interface exactly
// one vtable and one type_info, inside libvfsim_kernel (so RTTI and exceptions work across
// the plugin boundary).
#include <vfsim/body_law.hpp>
#include <vfsim/cell_block.hpp>
#include <vfsim/contact.hpp>
#include <vfsim/coupling.hpp>
#include <vfsim/error.hpp>
#include <vfsim/material.hpp>
#include <vfsim/plugin.hpp>
#include <vfsim/postprocessor.hpp>
#include <vfsim/surface_law.hpp>
#include <vfsim/viscosity.hpp>

namespace vfsim {

Error::Error(const std::string& what) : std::runtime_error(what) {}
Error::~Error() = default;
Material::~Material() = default;
Viscosity::~Viscosity() = default;
MaterialBlock::~MaterialBlock() = default;
PlaneStrainBlock::~PlaneStrainBlock() = default;
ViscosityBlock::~ViscosityBlock() = default;
SurfaceLaw::~SurfaceLaw() = default;
SurfaceBlock::~SurfaceBlock() = default;
Coupling::~Coupling() = default;
PressureDerivative::~PressureDerivative() = default;
TimeStepCheck::~TimeStepCheck() = default;
Contact::~Contact() = default;
StepView::~StepView() = default;
RunSetup::~RunSetup() = default;
Results::~Results() = default;
Postprocessor::~Postprocessor() = default;
BodyLaw::~BodyLaw() = default;

const char* kernel_fingerprint() { return VFSIM_BUILD_FINGERPRINT; }

}  // namespace vfsim
