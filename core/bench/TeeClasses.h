#pragma once
/// \file TeeClasses.h
/// An oracle of its own for the Solovey tee's full level, finer than the
/// pairwise windings (with bundle 123 and seed 1 those put its 5 minima in
/// 2 classes; by this oracle each is a class of its own).
/// Read along a direction a hair off x, the three disks' centres have one of
/// 6 left-to-right orders; a path changes order by swaps of two neighbours,
/// and at a swap one of the two passes above the other, the upper one in the
/// stem's mouth (the corridor is one disk wide). The stem is too narrow for
/// the third disk to be beside the upper one there, so "the third waits
/// higher in the stem" is fixed at each swap and labels it. A swap and its
/// reverse cancel; a vertical stack of three disks lets the order run once
/// around all 6 orders, and that loop is the only other relation (one per
/// stack). Each loop holds two swaps of the "third waits higher" kind:
/// writing one of them as the rest of its loop leaves words in free letters,
/// where cancelling back-and-forth swaps decides equality. Different words
/// are different classes; that equal words are one class is not proven (it
/// assumes each order region and each kind of swap is one contractible
/// piece). Nothing here shares code with the explorer's class test.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "bundle/Level.h"
#include "scene/Scene.h"
#include "spaces/Path.h"

namespace mex::tee {

using Order = std::array<int, 3>;  ///< Disks (1-3) from left to right.

/// One swap of two neighbours in the disks' order.
struct Swap {
    Order before;        ///< The order before the swap.
    Order after;         ///< The order after it.
    int over = 0;        ///< The disk that passes above the other.
    bool third = false;  ///< Whether the third disk waits higher in the stem.

    /// The same swap run backwards.
    Swap reversed() const { return {after, before, over, third}; }
    /// Same orders, same disk above, same label.
    bool operator==(const Swap& o) const;
    /// Any strict order, for maps.
    bool operator<(const Swap& o) const;
};

/// A sequence of swaps.
using Word = std::vector<Swap>;

/// The centres of disks 1-3 (x, y) at one waypoint.
using Centres = std::array<Eigen::Vector2d, 3>;

/// The loop of a vertical stack top/middle/bottom (disks): six swaps around
/// all six orders, the upper disk always the one passing above, the top disk
/// higher during the middle/bottom swaps.
Word stackLoop(int top, int middle, int bottom);

/// The reduced word of \p swaps: every stack relation used to rewrite its
/// loops' chosen letters, then back-and-forth swaps cancelled.
Word reduce(const Word& swaps);

/// The swaps of a path of disk centres, read along the direction at \p
/// angle; exact on each straight motion. \p clean turns false where the
/// reading is not sound: two swaps at one instant, a swap of disks that are
/// not neighbours, or a third disk in the band above the upper one that no
/// valid state has.
Word swaps(const std::vector<Centres>& path, double angle, bool& clean);

/// "1/2 1/3^ ...": per swap the disk above, the one below, ^ when the
/// third waits higher; "(empty)" for the empty word.
std::string text(const Word& w);

/// Whether this oracle reads \p level of \p scene: the shipped tee
/// (solovey_tee), a level with its three planar disks of radius 0.1 (the
/// size its "waits higher" threshold and band are set for), and a stem
/// (boxes stem_left, stem_right) wider than one disk and narrower than two.
bool applies(const Scene& scene, const Level& level);

/// The reduced word of \p path on \p level (applies() must hold), read at
/// three directions off x; empty if a reading is not clean or the
/// directions disagree.
std::string classWord(const Scene& scene, const Level& level, const Path& path);

}  // namespace mex::tee
