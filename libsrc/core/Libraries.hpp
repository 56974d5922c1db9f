// mSPH: loading model libraries named by `libs (...)` in system/controlDict.
// Loading a library runs its code (its registrars): libraries are looked up
// only in the installation's lib folder and in LD_LIBRARY_PATH.
#pragma once

#include <string>
#include <vector>

namespace msph {

class Dictionary;

//- The folders searched, in order.
std::vector<std::string> librarySearchPath();

//- Load one library by name ("msphKernels", "libmsphKernels.so" or a path).
//  Returns false (with the reason in `error`) when it cannot be loaded.
bool loadLibrary(const std::string& name, std::string& error);

//- Load every library of `libs` in dict; errors name file, line and key.
void loadLibraries(const Dictionary& dict, const char* key = "libs");

//- Names of the libraries loaded so far, in load order.
const std::vector<std::string>& loadedLibraries();

}  // namespace msph
