# The interaction pass: its interface and selection (InteractionPass.cpp) and
# the compiled variants for every built-in kernel x viscosity model x kernel
# correction, one source per dimension so the two compile in parallel.
# Linked into msphFoam: cases need not name it in `libs`.
msph_library(msphInteraction
  SOURCES InteractionPass.cpp Passes2D.cpp Passes3D.cpp
  LINK msphParticles msphTurbulence OpenMP::OpenMP_CXX)
# sqrt without errno (the pass never reads it): GCC will not vectorise a loop
# that calls std::sqrt otherwise (the correction gather's kernel loop, SphPass.hpp).
target_compile_options(msphInteraction PRIVATE -fno-math-errno)
