#pragma once
// What the Boost.Odeint methods (dp54, rkf78) share: the state algebra and the error checker.

#include <sailforce/host/stepper.hpp>

// controlled_runge_kutta copies its default-constructed error stepper, whose scratch arrays are
// filled before use: GCC 12 sees the copy of the unfilled arrays (-Wuninitialized) once the
// Fehlberg stepper is alone in its file. The warning's location is in odeint's headers.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#include <boost/numeric/odeint.hpp>
#pragma GCC diagnostic pop

namespace sailforce::host::steppers {
namespace odeint = boost::numeric::odeint;

using Algebra = odeint::runge_kutta_dopri5<StepperState>::algebra_type;
using Operations = odeint::runge_kutta_dopri5<StepperState>::operations_type;
// a_x = 1, a_dxdt = 0: tolerance abs + rel·|x| per component, as MATLAB's ode45.
using Checker = odeint::default_error_checker<double, Algebra, Operations>;

}  // namespace sailforce::host::steppers
