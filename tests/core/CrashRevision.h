#pragma once
// Revision k of the project the crash test saves over and over: regenerated identically by
// the saving child and the checking parent.
#include "TestUtil.h"

namespace ug::test {

inline std::unique_ptr<core::Project> crashRevision(int k)
{
    auto p = makeProject(512, 512, 8, 2, false);
    core::fillProject(*p, std::uint32_t(1000 + k), 0.2);
    return p;
}

} // namespace ug::test
