cmake_minimum_required(VERSION 3.20)
project(mSPH VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
option(MSPH_NATIVE "Compile with -march=native" ON)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
if(MSPH_NATIVE)
  add_compile_options(-march=native)
endif()
add_compile_options(-Wall -Wextra)
# ./Allwmake -sanitize: AddressSanitizer and UndefinedBehaviorSanitizer, any
# undefined behaviour fatal, so a test that meets one fails. -O1 with line
# tables (-g1) and without ASan's use-after-scope poisoning of every stack
# temporary: that poisoning, on the Eigen temporaries of the pair loops, made
# the sanitized unit tests 3x slower and their build 1.6x (README, Quick start);
# -O1 builds 1.6x faster than -O2 and runs 10% slower.
option(MSPH_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(MSPH_SANITIZE)
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -g1 -DNDEBUG")
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
                      -fno-sanitize-address-use-after-scope)
  add_link_options(-fsanitize=address,undefined)
endif()

# Everything lands directly in platforms/<opt>/{bin,lib}: the build tree is the
# installation, as in OpenFOAM, so tests run exactly what users run.
if(NOT MSPH_PLATFORM_DIR)
  set(MSPH_PLATFORM_DIR ${CMAKE_SOURCE_DIR}/platforms/linux64GccDPOpt)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${MSPH_PLATFORM_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${MSPH_PLATFORM_DIR}/lib)
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)
set(CMAKE_BUILD_RPATH "${MSPH_PLATFORM_DIR}/lib")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)

add_subdirectory(libsrc)
add_subdirectory(applications)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
