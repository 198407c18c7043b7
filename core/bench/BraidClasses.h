#pragma once
/// \file BraidClasses.h
/// An oracle of its own for the Bhattacharya square's full level, finer
/// than the pairwise windings: three disks in a square with nothing inside
/// it, whose ways are braids. Read along a direction off the axes, the
/// disks' centres have a left-to-right order; a path changes it by swaps of
/// two neighbours, one passing on the far side of the other, and the swaps
/// spell the path's braid (sigma_i for neighbours i, i + 1 when the left one
/// passes on the far side, its inverse when on the near side). Two paths with the same ends are
/// one class of the three points' configuration space if and only if their
/// braids are equal, which their reduced Burau matrices decide: that
/// representation is faithful for three strands. The disks' own space sits
/// inside the points' one, so different braids prove different classes
/// (equal braids do not prove one class of the disks, whose size may rule
/// some deformations out). The windings are the braid's abelian part: the
/// braid relation s1 s2 s1 = s2 s1 s2 joins minima that wind alike, and two
/// braids that wind alike can still differ. Shares no code with the
/// explorer's class test.

#include <map>
#include <string>
#include <vector>

#include "bundle/Level.h"
#include "scene/Scene.h"
#include "spaces/Path.h"

namespace mex::braids {

/// A braid word: +i for sigma_i, -i for its inverse (i = 1, 2).
using Word = std::vector<int>;

/// A Laurent polynomial in t with integer coefficients (exponent -> coefficient).
using Laurent = std::map<int, long long>;

/// Whether the oracle reads \p level: the full level of the shipped
/// Bhattacharya square (three disks in R2, walls only).
bool applies(const Scene& scene, const Level& level);

/// The braid that \p path (on a level applies() reads) spells.
Word braidWord(const Scene& scene, const Level& level, const Path& path);

/// The reduced Burau matrix of \p word, row by row (2 x 2).
std::vector<Laurent> burau(const Word& word);

/// The class of \p path as text: its braid's Burau matrix, so equal text
/// is one braid.
std::string classWord(const Scene& scene, const Level& level, const Path& path);

}  // namespace mex::braids
