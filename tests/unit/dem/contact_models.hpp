#pragma once
// The eight specialisations of the contact law (ModelVariant, dem/contact/contact_model.hpp) as
// a typed-test list, for the kernels that must hold on every one.

#include <gtest/gtest.h>

#include "dem/contact/model_traits.hpp"

namespace gs::dem {

using AllContactModels =
    ::testing::Types<ContactModel<true, true, true>, ContactModel<true, true, false>,
                     ContactModel<true, false, true>, ContactModel<true, false, false>,
                     ContactModel<false, true, true>, ContactModel<false, true, false>,
                     ContactModel<false, false, true>, ContactModel<false, false, false>>;

}  // namespace gs::dem
