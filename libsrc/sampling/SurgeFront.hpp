// mSPH: the surge front of a dam break, measured as Martin & Moyce did.
//
//   x_f = max over fluid a with height_a < 2h above the floor and at least
//         `minNeighbours` fluid neighbours besides itself, of
//         (x_a - origin) . direction + dx/2
//
// `origin` is the wall face behind the column, so x_f(0) is the column width.
// Heights are measured along -g. Writes postProcessing/<name>/<startTime>/front.dat
// every `interval` steps:  # time [s]  front [m]
//
//   system/probesDict:
//     front { type surgeFront; origin (0 0); direction (1 0); floor 0; }
#pragma once

#include "particles/SphModels.hpp"

#include <fstream>

namespace msph {

template <int dim>
class SurgeFront final : public FunctionObject<dim> {
public:
    SurgeFront(const typename FunctionObject<dim>::Context& context, const Dictionary& dict);
    void execute(const SolverView<dim>& view) override;
    bool due(double, long step) const override { return step % interval_ == 0; }

    //- The front position for a state (also used by tests).
    static double front(const SolverView<dim>& view, const Vector<dim>& origin, const Vector<dim>& direction,
                        double floor, int minNeighbours);

private:
    Vector<dim> origin_, direction_;
    double floor_;
    int minNeighbours_;
    long interval_;
    std::ofstream out_;
};

}  // namespace msph
