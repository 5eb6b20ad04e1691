// A frame rendered across the ranks of a spread run (mpirun): each rank renders the base
// planes of its own nodes (owner_of), and the ranks share them once a frame. Every rank
// gets every node's rectangle and sample count, which is all that plans the frame (the
// pipeline's stages, the tiles each board receives and sends, the renderer's modeled time);
// rank 0 gets every node's pixels too, which the display's golden check composes, pixel by
// pixel, as in one process. A base plane of another rank is, on ranks other than 0, a
// shell: its rectangle with no pixels (img.px, wide and depth empty), which nothing there
// reads (a host DMAs only its own node's tiles).
#pragma once

#include <vector>

#include "golden_sbp.h"
#include "rank_exchange.h"

namespace sepia {

// The nodes of `nodes` this rank renders (owner_of(n) == its rank).
std::vector<bool> nodes_of_rank(int nodes, const RankExchange& ranks);

// `scene`'s nodes flagged in `mine` rendered here, the others empty: fills in the others'
// from the ranks that rendered them (above). Collective: every rank calls it for every
// frame, in frame order, on `ranks` (a channel of the renderer's thread alone).
void share_base_planes(FrameScene& scene, const std::vector<bool>& mine, RankExchange& ranks);

}  // namespace sepia
