// Shared parameterisation of the numerics tests: every kernel in 1-D, 2-D and 3-D.

#ifndef CSPH_TEST_PARAMS_H
#define CSPH_TEST_PARAMS_H

#include "csph_test_cloud.h"

#include <gtest/gtest.h>

#include <string>
#include <tuple>

namespace CSPHTestCloud {

using KernelAndDim = std::tuple<KernelType, int>;

inline auto all_kernels_and_dims()
{
  return ::testing::Combine(::testing::Values(KernelType::CUBIC_SPLINE, KernelType::WENDLAND_C2),
                            ::testing::Values(1, 2, 3));
}

inline std::string kernel_and_dim_name(const ::testing::TestParamInfo<KernelAndDim> &info)
{
  return type_name(std::get<0>(info.param)) + "_" + std::to_string(std::get<1>(info.param)) + "D";
}

}    // namespace CSPHTestCloud

#endif
