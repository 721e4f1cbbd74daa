#pragma once
// The media an animator paints with; each is a parameter set over the same canvas state.
#include <optional>
#include <string_view>

namespace ug::sim {

enum class Medium : int { Watercolour = 0, Gouache, Impasto, Pastel, Pencil };
inline constexpr int kMediumCount = 5;

// Substrate under the paint: glass over a light table, or a paper texture.
enum class Substrate : int { Glass = 0, HotPress, ColdPress, Rough };
inline constexpr int kSubstrateCount = 4;

constexpr std::string_view mediumId(Medium m)
{
    constexpr std::string_view ids[] = {"watercolour", "gouache", "impasto", "pastel", "pencil"};
    return ids[int(m)];
}
constexpr std::string_view substrateId(Substrate s)
{
    constexpr std::string_view ids[] = {"glass", "hot-press", "cold-press", "rough"};
    return ids[int(s)];
}
inline std::optional<Medium> mediumFromId(std::string_view id)
{
    for (int i = 0; i < kMediumCount; ++i)
        if (mediumId(Medium(i)) == id)
            return Medium(i);
    return std::nullopt;
}
inline std::optional<Substrate> substrateFromId(std::string_view id)
{
    for (int i = 0; i < kSubstrateCount; ++i)
        if (substrateId(Substrate(i)) == id)
            return Substrate(i);
    return std::nullopt;
}

} // namespace ug::sim
