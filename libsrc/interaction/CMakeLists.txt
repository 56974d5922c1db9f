# The interaction pass: its interface and selection (InteractionPass.cpp) and
# the compiled variants for every built-in kernel x viscosity model x kernel
# correction, one source per dimension so the two compile in parallel.
# Linked into msphFoam: cases need not name it in `libs`.
msph_library(msphInteraction
  SOURCES InteractionPass.cpp Passes2D.cpp Passes3D.cpp
  LINK msphParticles msphTurbulence OpenMP::OpenMP_CXX)
# sqrt without errno (the pass never reads it): GCC will not vectorise a loop
# that calls std::sqrt otherwise (the correction gather's kernel loop, SphPass.hpp).
# No floating-point traps (the project never enables them): GCC 12 turns the
# kernels' (1 - q)_+^3 into a branch around the cube, and with traps assumed it
# may not compute the cube in every lane, so on AVX2 (no AVX-512 masks) it did
# not vectorise the correction gather's kernel loop. Values are unchanged: the
# flag lets the compiler compute and discard, never reorder.
target_compile_options(msphInteraction PRIVATE -fno-math-errno -fno-trapping-math)
