#include "interaction/RegisterPasses.hpp"

namespace {
const struct Registration {
    Registration() { msph::addPasses<3>(); }
} registration;
}  // namespace
