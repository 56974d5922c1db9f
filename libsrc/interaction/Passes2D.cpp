#include "interaction/RegisterPasses.hpp"

namespace {
const struct Registration {
    Registration() { msph::addPasses<2>(); }
} registration;
}  // namespace
