#include "CanvasState.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace ug::sim {

namespace {
constexpr const char* kFixedNames[kFixedChannels] = {"water",    "velocity.u",   "velocity.v", "pressure",
                                                     "capillary", "paint.volume", "wetness",    "wet.mask",
                                                     "paint.volume.dry"};
}

bool CanvasGeometry::isValid() const
{
    return width > 0 && height > 0 && width <= kMaxGridSide && height <= kMaxGridSide &&
           std::isfinite(widthMm) && std::isfinite(heightMm) && widthMm > 0.0 && heightMm > 0.0 &&
           widthMm <= kMaxMm && heightMm <= kMaxMm;
}

CanvasState::CanvasState(int width, int height, int pigmentSlots)
{
    if (pigmentSlots < 0 || pigmentSlots > kMaxPigmentSlots)
        throw std::invalid_argument("pigment slot count must be 0.." + std::to_string(kMaxPigmentSlots) + ", got " +
                                    std::to_string(pigmentSlots));
    m_pigmentSlots = pigmentSlots;
    m_grid = TiledGrid(width, height, channelCountFor(pigmentSlots));
}

std::string CanvasState::channelName(int channel)
{
    if (channel < 0)
        return {};
    if (channel < kFixedChannels)
        return kFixedNames[channel];
    const int slot = (channel - kFixedChannels) / kChannelsPerPigment;
    const bool deposited = (channel - kFixedChannels) % kChannelsPerPigment == 1;
    return std::string(deposited ? "deposited." : "suspended.") + std::to_string(slot);
}

int CanvasState::channelFromName(std::string_view name)
{
    for (int i = 0; i < kFixedChannels; ++i)
        if (name == kFixedNames[i])
            return i;
    for (auto [prefix, offset] : {std::pair<std::string_view, int>{"suspended.", 0}, {"deposited.", 1}}) {
        if (name.substr(0, prefix.size()) != prefix)
            continue;
        auto digits = name.substr(prefix.size());
        int slot = -1;
        auto [p, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), slot);
        if (ec != std::errc() || p != digits.data() + digits.size() || slot < 0 || slot >= kMaxPigmentSlots)
            return -1;
        return kFixedChannels + kChannelsPerPigment * slot + offset;
    }
    return -1;
}

} // namespace ug::sim
