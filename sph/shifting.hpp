// Particle shifting: after each step's integration the fluid particles move by a small
// displacement that keeps them evenly spread (a Lagrangian flow otherwise strings them out along
// its streamlines, and the SPH sums lose accuracy on the disordered set). The scene's shifting
// effect builds one (family "shifting", sph/effects/registry.cpp); Simulation applies it after
// the integrator's step, while the periodic images are still there, so particles at a periodic
// edge see their neighbours across it.
#pragma once
#include "sph/cell_list.hpp"
#include "sph/particles.hpp"

namespace keel {

class ShiftingPass {
 public:
  virtual ~ShiftingPass() = default;
  // Moves the fluid particles of `p` (positions at the end of a step of length dt; the cell
  // list of that step; images at their originals' positions).
  virtual void apply(Particles& p, const CellList& cells, double dt) = 0;
};

}  // namespace keel
