// blockParticles: fills the case's blocks with particles and writes the
// start-time directory (OpenFOAM's blockMesh, for particles).
//
// system/blockParticlesDict:
//   dimension 2;
//   dx        0.0047625;            // particle spacing [m]
//   fluid                            // lattices at (i + 1/2) dx from the faces
//   {
//       column { type box; min (0 0); max (0.05715 0.1143); }
//       jet    { type box; min (0.2 0.05); max (0.25 0.07); U (10 0); }   // optional initial velocity [m/s]
//   }
//   walls                            // the box's inner faces are the wall faces
//   {
//       tank { type box; min (0 0); max (0.4572 0.2286); layers 2; layout lattice; open (yMax); }
//       step { type box; min (0.3 0); max (0.35 0.05); solid yes; layers 3; }   // an obstacle
//   }
//   A solid box is a body in the flow: its outer faces are the wall faces,
//   filled on a lattice `layers` deep inside them, and fluid is cleared from
//   it and from within dx/2 of it.
//
// Fluid starts at hydrostatic density below the top of its block; boundary
// particles beneath and beside a block (within the wall thickness plus dx of
// it) likewise, other boundary particles at rho0 (NUMERICS.md).
#include "core/Application.hpp"
#include "core/Time.hpp"
#include "particles/ParticleGenerators.hpp"
#include "particles/ParticleIO.hpp"
#include "particles/PhysicalProperties.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>

namespace msph {
namespace {

template <int dim>
struct FluidBlock {
    Vector<dim> min, max;
    double top;  // height of the still surface along -g
    Vector<dim> U = Vector<dim>::Zero();
};

template <int dim>
void build(const Arguments& args, const Dictionary& dict, const Time& runTime) {
    dict.checkKeys({"dimension", "dx", "fluid", "walls"});
    const PhysicalProperties<dim> props(Dictionary::read(args.path("constant/physicalProperties")));
    const double dx = dict.getPositive("dx");
    const double rho0 = props.rho0;
    const double mass = rho0 * std::pow(dx, dim);
    const double gMag = props.g.norm();
    const Vector<dim> up = gMag > 0 ? Vector<dim>(-props.g / gMag) : Vector<dim>::Unit(dim - 1);

    auto readBox = [&](const Dictionary& b, Vector<dim>& min, Vector<dim>& max) {
        const std::string type = b.get<std::string>("type");
        if (type != "box") b.fatal(b.entry("type"), "unknown shape '" + type + "'\nValid shapes are: box");
        min = b.getVector<dim>("min");
        max = b.getVector<dim>("max");
        for (int d = 0; d < dim; ++d)
            if (max[d] - min[d] < dx) b.fatal(b.entry("max"), "the box must be at least dx wide along every axis");
    };
    auto topOf = [&](const Vector<dim>& min, const Vector<dim>& max) {
        double top = -1e300;
        for (int corner = 0; corner < (1 << dim); ++corner) {
            Vector<dim> c;
            for (int d = 0; d < dim; ++d) c[d] = (corner >> d) & 1 ? max[d] : min[d];
            top = std::max(top, up.dot(c));
        }
        return top;
    };

    // The walls first: the fluid blocks are cleared from the solid ones.
    struct Wall {
        Vector<dim> min, max;
        int layers;
        WallLayout layout;
        std::array<bool, 2 * dim> open{};
        bool solid;
    };
    std::vector<Wall> walls;
    const Dictionary& wallDict = dict.subDictOrEmpty("walls");
    for (const Entry& e : wallDict.entries()) {
        if (!e.isDict()) wallDict.fatal(e, "expected a wall dictionary '{ type box; min ...; max ...; layers 2; }'");
        const Dictionary& w = *e.dict;
        w.checkKeys({"type", "min", "max", "layers", "layout", "open", "solid"});
        Wall wall;
        readBox(w, wall.min, wall.max);
        wall.layers = w.getOrDefault<int>("layers", 2);
        if (wall.layers < 2) w.fatal(w.entry("layers"), "dynamic boundaries need at least 2 layers, found " +
                                                            std::to_string(wall.layers));
        wall.solid = w.getOrDefault<bool>("solid", false);
        const std::string layoutName = w.getOrDefault<std::string>("layout", "lattice");
        if (layoutName != "lattice" && layoutName != "staggered")
            w.fatal(w.entry("layout"), "unknown layout '" + layoutName + "'\nValid layouts are: lattice staggered");
        wall.layout = layoutName == "staggered" ? WallLayout::staggered : WallLayout::lattice;
        if (wall.solid && wall.layout != WallLayout::lattice)
            w.fatal(w.entry("layout"), "a solid box is filled on the lattice: 'layout staggered' is for a tank's walls");
        for (const std::string& face : w.getWordListOrDefault("open")) {
            const int i = faceIndex(face, dim);
            if (i < 0)
                w.fatal(w.entry("open"), "unknown face '" + face + "'\nValid faces are: xMin xMax yMin yMax" +
                                             std::string(dim == 3 ? " zMin zMax" : ""));
            wall.open[i] = true;
        }
        walls.push_back(wall);
    }

    ParticleSet<dim> P;
    std::vector<FluidBlock<dim>> blocks;
    std::size_t cleared = 0;
    const Dictionary& fluidDict = dict.subDict("fluid");
    for (const Entry& e : fluidDict.entries()) {
        if (!e.isDict()) fluidDict.fatal(e, "expected a block dictionary '{ type box; min ...; max ...; }'");
        e.dict->checkKeys({"type", "min", "max", "U"});
        FluidBlock<dim> b;
        readBox(*e.dict, b.min, b.max);
        if (e.dict->found("U")) b.U = e.dict->getVector<dim>("U");
        b.top = topOf(b.min, b.max);
        blocks.push_back(b);
        // a block that is not a whole number of spacings holds less water than its size says
        for (int d = 0; d < dim; ++d) {
            const double length = b.max[d] - b.min[d], rows = std::floor(length / dx + 1e-9);
            if (length - rows * dx > 1e-6 * dx) {
                char percent[16];
                std::snprintf(percent, sizeof percent, "%.1f", 100 * (1 - rows * dx / length));
                std::cout << "Warning: fluid block '" << e.keyword << "' is " << length << " m along " << "xyz"[d]
                          << ", not a whole number of dx = " << dx << " m: its " << rows << " rows fill "
                          << rows * dx << " m (" << percent << "% less); make the block a multiple of dx to fill it\n";
            }
        }
        const double top = b.top;
        for (const auto& x : fillBox<dim>(b.min, b.max, dx)) {
            const bool inSolid = std::any_of(walls.begin(), walls.end(), [&](const Wall& w) {
                return w.solid && clearedBySolid<dim>(x, w.min, w.max, dx);
            });
            if (inSolid) {
                ++cleared;
                continue;
            }
            const double depth = top - up.dot(x);
            P.add(x, b.U, props.eos.density(rho0 * gMag * depth), mass, fluid);
        }
    }

    std::size_t nWall = 0;
    for (const Wall& w : walls) {
        const double thickness = w.layers * dx + dx;
        const auto positions = w.solid ? solidBox<dim>(w.min, w.max, dx, w.layers, w.open)
                                       : wallBox<dim>(w.min, w.max, dx, w.layers, w.layout, w.open);
        for (const auto& x : positions) {
            double rho = rho0;
            for (const auto& b : blocks) {
                bool near = true;
                for (int d = 0; d < dim; ++d)
                    near = near && x[d] > b.min[d] - thickness && x[d] < b.max[d] + thickness;
                const double depth = b.top - up.dot(x);
                if (near && depth > 0) rho = std::max(rho, props.eos.density(rho0 * gMag * depth));
            }
            P.add(x, Vector<dim>::Zero(), rho, mass * wallMassFactor(w.layout), boundary);
            ++nWall;
        }
    }
    if (P.count(fluid) == 0) dict.fatal("fluid", "no fluid particles: every fluid block is empty");

    const std::vector<double> p;
    writeTimeDirectory<dim>(args.caseDir, runTime.startName(), P, p, TimeState{runTime.startTime(), 0, 0},
                            runTime.binary(), runTime.writePrecision());
    std::cout << "Fluid particles    : " << P.count(fluid) << "\nBoundary particles : " << nWall;
    if (cleared > 0) std::cout << "\nCleared by solids  : " << cleared << " fluid particles";
    std::cout << "\nWritten to         : " << runTime.startName() << "/particles" << std::endl;
}

}  // namespace
}  // namespace msph

int main(int argc, char** argv) {
    msph::Application app("blockParticles",
                          "Fills the fluid blocks and walls of system/blockParticlesDict and writes the start time.");
    return app.run([&] {
        msph::Arguments args;
        if (!app.parse(argc, argv, args)) return 0;
        const msph::Dictionary controlDict = app.openCase(args);
        const msph::Time runTime(controlDict, args.caseDir, msph::Time::Start::atStartTime);  // as blockMesh
        const msph::Dictionary dict = msph::Dictionary::read(args.path("system/blockParticlesDict"));
        const int dim = dict.get<int>("dimension");
        if (dim == 2) msph::build<2>(args, dict, runTime);
        else if (dim == 3) msph::build<3>(args, dict, runTime);
        else dict.fatal(dict.entry("dimension"), "expected 2 or 3, found " + std::to_string(dim));
        return 0;
    });
}
