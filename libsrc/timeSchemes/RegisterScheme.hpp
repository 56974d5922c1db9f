// mSPH: registers a time scheme for both dimensions from its own source file.
#pragma once

#include "timeSchemes/TimeScheme.hpp"

namespace msph {

template <template <int> class Scheme>
struct RegisterScheme {
    explicit RegisterScheme(const std::string& name) {
        TimeScheme<2>::table().add(name, [](const Dictionary&) { return std::make_unique<Scheme<2>>(); });
        TimeScheme<3>::table().add(name, [](const Dictionary&) { return std::make_unique<Scheme<3>>(); });
    }
};

}  // namespace msph
