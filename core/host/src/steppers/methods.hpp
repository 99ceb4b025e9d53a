#pragma once
// The factories of the methods, one file each; stepper_registry.cpp puts them in the table.

#include <sailforce/host/stepper.hpp>

#include <memory>

namespace sailforce::host::steppers {

std::unique_ptr<Stepper> make_dp54(const StepperTolerances& tol);
std::unique_ptr<Stepper> make_rkf78(const StepperTolerances& tol);
std::unique_ptr<Stepper> make_rk8pd(const StepperTolerances& tol);

}  // namespace sailforce::host::steppers
