// Regression test: PCL's libpcl_ml exports its own copy of libsvm's
// functions. Without care the dynamic loader binds svm_* to it, and a model
// trained with one layout and saved with the other crashes
// (svm_save_model segfaulted in `floorwatch train`).
#include <dlfcn.h>

#include <string>

#include <gtest/gtest.h>
#include <libsvm/svm.h>

#include "core/eval/training.h"

namespace floorwatch {
namespace {

std::string LibraryOf(void* symbol) {
  Dl_info info;
  if (dladdr(symbol, &info) == 0 || info.dli_fname == nullptr) return "";
  return info.dli_fname;
}

TEST(LibsvmBindingTest, SvmFunctionsComeFromDebiansLibsvmNotPclMl) {
  for (void* fn : {reinterpret_cast<void*>(&svm_train), reinterpret_cast<void*>(&svm_save_model),
                   reinterpret_cast<void*>(&svm_predict_values)}) {
    const std::string lib = LibraryOf(fn);
    EXPECT_NE(lib.find("libsvm.so"), std::string::npos) << lib;
    EXPECT_EQ(lib.find("pcl_ml"), std::string::npos) << lib;
  }
}

}  // namespace
}  // namespace floorwatch
