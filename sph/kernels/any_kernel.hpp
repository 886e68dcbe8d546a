// The kernel a scene chose, as a variant: std::visit compiles the caller once per kernel.
#pragma once
#include <variant>

#include "sph/kernels/kernels.hpp"

namespace keel {
using AnyKernel = std::variant<WendlandC2, CubicSpline, QuinticSpline, Gaussian>;
}
