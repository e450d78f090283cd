#pragma once
// Which body pairs of a collision world are never checked, and why (MoveIt's "allowed collision
// matrix"): adjacent links, the file's IgnoreCollision lists, pairs that never (or always)
// collide at any configuration, pairs of bodies that cannot move relative to each other.

#include <simox/core/export.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace simox::collision
{

using BodyIndex = std::uint32_t;

/// Why a pair is not checked. `Checked` means it is.
enum class AllowedReason : std::uint8_t
{
    Checked = 0,
    SameBody,      ///< a body against itself
    Adjacent,      ///< parent and child link (no link with geometry between them)
    IgnoredByFile, ///< named in a <Physics><IgnoreCollision> of the model file
    NeverCollide,  ///< no collision at any of the sampled configurations
    AlwaysCollide, ///< in collision at every sampled configuration (a modelling overlap)
    FixedTogether, ///< neither can move relative to the other (two obstacles, one rigid link)
    User,          ///< allowed by the caller
};

/// "adjacent", "ignored-by-file", ... (the words the saved file uses).
SIMOX_CORE_EXPORT const char* reasonName(AllowedReason reason);

/// A symmetric matrix over the bodies of one world: for each pair, whether it is checked.
class SIMOX_CORE_EXPORT AllowedCollisionMatrix
{
  public:
    AllowedCollisionMatrix() = default;
    explicit AllowedCollisionMatrix(std::size_t bodies);

    std::size_t size() const { return size_; }

    /// Marks the pair as not checked. A pair keeps its first reason: the cheaper-to-explain
    /// one (adjacent before sampled) stays when several apply.
    void allow(BodyIndex a, BodyIndex b, AllowedReason reason);
    /// Makes the pair checked again.
    void check(BodyIndex a, BodyIndex b);

    bool allows(BodyIndex a, BodyIndex b) const { return reason(a, b) != AllowedReason::Checked; }
    AllowedReason reason(BodyIndex a, BodyIndex b) const
    {
        return static_cast<AllowedReason>(reasons_[index(a, b)]);
    }

    /// How many pairs (a < b) are allowed for `reason`.
    std::size_t count(AllowedReason reason) const;

  private:
    std::size_t index(BodyIndex a, BodyIndex b) const
    {
        return static_cast<std::size_t>(a) * size_ + b;
    }
    std::size_t size_ = 0;
    std::vector<std::uint8_t> reasons_;
};

/// One sampled entry of a saved matrix, by body name (names survive a change of body order).
struct SampledPair
{
    std::string first;
    std::string second;
    AllowedReason reason = AllowedReason::NeverCollide;
};

/// The saved form of the sampled entries (NeverCollide, AlwaysCollide), computed once per robot
/// as MoveIt's setup assistant does. Fields are separated by tabs (node names hold spaces):
///
///     # simox allowed collisions 1
///     robot<TAB>ArmarIII
///     samples<TAB>10000<TAB>seed<TAB>1
///     never<TAB>Shoulder 1 L<TAB>Hip Yaw
///     always<TAB>Head Base<TAB>Neck_1_Pitch
struct SampledAllowedPairs
{
    std::string robot;
    std::size_t samples = 0;
    std::uint64_t seed = 0;
    std::vector<SampledPair> pairs;
};

/// Writes the file atomically (a temporary file renamed over `path`).
SIMOX_CORE_EXPORT void saveSampledAllowedPairs(const std::string& path,
                                               const SampledAllowedPairs& pairs);

/// Reads a file written by saveSampledAllowedPairs. Throws simox::Exception `FILE:LINE: ...`
/// for a line that is not what the format expects.
SIMOX_CORE_EXPORT SampledAllowedPairs loadSampledAllowedPairs(const std::string& path);

} // namespace simox::collision
