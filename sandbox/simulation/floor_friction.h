#pragma once
// Coulomb friction of the floor on the whole system, eq. (1), with stiction.
// Pure arithmetic (no Box2D) so it can be checked by hand.
//
// Box2D integrates v <- (v + h F / m) / (1 + h c) with c the damping rate that
// carries the viscous part of eq. (1). Over one step the Coulomb force is the
// one that stops the system if that needs no more than mu_f m g (stiction),
// else mu_f m g against the velocity the step would otherwise produce (sliding).

#include <Eigen/Core>

namespace carry::sandbox {

/// The Coulomb force on the system's centre of mass for the next step [N].
/// mass m [kg], limit mu_f m g [N], velocity of the centre of mass v [m/s],
/// sum of the other applied forces F [N], step h [s].
Eigen::Vector2d coulomb_force(double mass, double limit, const Eigen::Vector2d& v,
                              const Eigen::Vector2d& applied, double h);

/// The same for rotation, in the non-paper mode with a Coulomb moment: inertia
/// J [kg m^2], limit mu_f m g arm [N m], angular velocity w, applied moment T.
double coulomb_moment(double inertia, double limit, double w, double applied, double h);

}  // namespace carry::sandbox
