// A user's own model library, as a user would write one: a function object
// registered by name, loaded through `libs (msphTestUserModel)`.
#include "particles/SphModels.hpp"

namespace {

class ParticleCounter final : public msph::FunctionObject<2> {
public:
    ParticleCounter(const Context&, const msph::Dictionary&) {}
    void execute(const msph::SolverView<2>&) override {}
};

const msph::Registrar<msph::FunctionObject<2>::Factory> reg(
    msph::FunctionObject<2>::table(), "particleCounter",
    [](const msph::FunctionObject<2>::Context& c, const msph::Dictionary& d) {
        return std::make_unique<ParticleCounter>(c, d);
    });

}  // namespace
