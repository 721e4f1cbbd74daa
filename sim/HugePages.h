#pragma once
// Frame-sized buffers backed by transparent huge pages where the system offers them: the
// first touch of a fresh 25 MB buffer then costs a dozen page faults instead of thousands
// (some 60 ms on a virtual machine, per buffer). Only advice to the kernel: contents and
// behaviour are unchanged, and elsewhere it does nothing.
#include <cstddef>
#include <vector>

namespace ug::sim {

// Advises the whole 2 MB pages inside [data, data + bytes); small ranges are left alone.
void adviseHugePages(void* data, std::size_t bytes);

// v.resize(n); storage that has to grow is allocated afresh and advised before it is touched.
template <class T>
void resizeLarge(std::vector<T>& v, std::size_t n)
{
    if (v.capacity() < n) {
        std::vector<T> fresh;
        fresh.reserve(n);
        adviseHugePages(fresh.data(), n * sizeof(T));
        fresh.insert(fresh.end(), v.begin(), v.end());
        v.swap(fresh);
    }
    v.resize(n);
}

} // namespace ug::sim
