#pragma once
// Stress resultants carried from the stress points to the particles (Frame::membrane, moment,
// shear; core/simulation/frames.cpp): at particle a the mean of its stress points' values with
// the weights w_s |N_a(x_s)| (quadrature weight times the particle's MLS shape function there).
// A stress point's n, m and q are components in its own frame (tangent1, tangent2); each is turned
// into the particle's frame before it is added: T' = R T R^T for the symmetric tensors n and m,
// q' = R q, R the rotation by the angle of the stress point's tangent1 seen in the particle's
// tangent plane. Without the rotation, on a shape whose frames turn from point to point (a
// disc's or a cap's polar frames, a mesh's frames on a curved surface) n11 was mixed with n22
// by sin^2 of the angle between the frames, of order (support radius / radius of turning)^2.
#include <array>
#include <vector>

#include "core/model/shell_model.hpp"
#include "core/shell/kernel.hpp"

namespace shellsph {

struct ParticleResultants {
  std::vector<Vec3> membrane;                // n11, n22, n12 [N/m], particle frame
  std::vector<Vec3> moment;                  // m11, m22, m12 [N m/m], particle frame
  std::vector<std::array<double, 2>> shear;  // q1, q2 [N/m], particle frame
};

// `res` holds one entry per stress point of `T` (the kernel's tables over the particles P and
// the stress points Q). A particle that no stress point sees gets zeros.
ParticleResultants average_to_particles(const shell::Tables& T, const ParticleSet& P,
                                        const StressPointSet& Q, const shell::Resultants& res);

}  // namespace shellsph
