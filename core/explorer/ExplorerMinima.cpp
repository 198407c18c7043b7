/// \file ExplorerMinima.cpp
/// Explorer::findMinima (paper Alg. 1 line 7): candidate routes through the
/// sparse roadmap, optimized two at a time, kept when they are new minima
/// that project onto the expanded one. Apart from Explorer.cpp, which grows
/// the roadmaps, because it is the other half of an expansion.
#include <algorithm>
#include <atomic>
#include <future>
#include <limits>
#include <optional>
#include <tuple>

#include "explorer/Expansion.h"
#include "explorer/Explorer.h"
#include "minima/Cycling.h"
#include "minima/Deformation.h"
#include "minima/KnownClasses.h"
#include "minima/PathOptimizer.h"
#include "minima/Winding.h"
#include "roadmap/AlternativePaths.h"
#include "roadmap/WindingRoutes.h"

namespace ob = ompl::base;

namespace mex {

void Explorer::findMinima(Expansion& e, int id, const ob::PlannerTerminationCondition& cancel,
                          ExpansionResult& result, const MinimumCallback& onMinimum,
                          Search search) {
    const bool lastRound = search == Search::Last;
    const int k = tree_.node(id).level + 1;
    const LevelContext& c = *contexts_[k];
    const PathOptimizer optimizer(c);
    AlternativePaths paths(e.sparse.graph(), e.sparse.start(), e.sparse.goal());
    // An expansion that runs in rounds calls this once per round: N holds
    // for the expansion as a whole, the candidate cap for each round.
    // An early search lists one minimum at most: its routes are tree
    // searches' about one minimum, and nothing off the plane certifies that
    // a second is another class rather than a variant the first would
    // deform into (the drones' full level: turns out and back by the
    // trunk listed beside the flat way). The rounds after see more.
    const int wanted = std::min(search == Search::Early ? 1 : params_.minimaPerExpansion,
                                params_.minimaPerExpansion - static_cast<int>(result.added.size()));
    // The search ends once kIdleCandidates * N optimized candidates in a row
    // brought no new class, or after kMostCandidates * N in all: a roadmap's
    // routes bring new classes in bursts (the tee's full level: candidates
    // 4, 6 and 20), and a fixed cap cut the late ones off.
    const int idleCandidates = kIdleCandidates * params_.minimaPerExpansion;
    // An early search is a first search whose routes are the tree searches'.
    const bool early = search == Search::Early;
    const bool first = search == Search::First || early;
    const int maxCandidates =
        first ? kFirstCandidates : kMostCandidates * params_.minimaPerExpansion;
    int optimized = 0, sinceNew = 0;
    // Known minima of this parent, and the cycling ones hidden: new ones
    // must not deform into them.
    // Minima of one class converge to nearly one path (the optimizer keeps
    // classes and runs to a fixed point), so the tube only absorbs what its
    // tolerance leaves: wider, it merged an arm passing in front of the other
    // with one passing behind it.
    KnownClasses known(*scene_, c, kSameMinimumTube * c.measure());
    // The same classes by their polished members: two optimized variants of
    // one class can both stall short of its minimum, each too far from the
    // other for any rung test (one disk waiting deep in its pocket, or the
    // other in the opposite one), and polished, they meet. Apart from
    // `known`, whose looser members screen the routes: taut members alone
    // screen fewer of them, and their variants then fill the candidate cap.
    KnownClasses polishedKnown(*scene_, c, kSameMinimumTube * c.measure());
    std::vector<int> nodeOfClass;  // the listed minimum of each class, or -1 when hidden
    // Minima of a first search come from a young roadmap's wiggly routes
    // and may be a poor member of their class: they screen routes in first
    // searches only, so that the class's routes of the grown roadmap are
    // still optimized, as they would be without first searches, and a
    // shorter member takes their place. On planar levels the first member
    // that joins the class screens, from the next searches on too
    // (rejoined below); elsewhere a class is its shortest member
    // (KnownClasses), so it screens once a shorter one replaced the first
    // minimum.
    auto firstListed = [&](int node) {
        return std::find(e.firstListed.begin(), e.firstListed.end(), node) != e.firstListed.end();
    };
    const bool planar = allRigidPlanar(c.level());
    auto addClass = [&](const Path& loose, const Path& polished, int node) {
        known.add(loose, first || !firstListed(node));
        polishedKnown.add(polished);
        nodeOfClass.push_back(node);
    };
    for (const Path& p : e.hidden)
        addClass(p, p, -1);
    for (int child : tree_.node(id).children)
        addClass(tree_.node(child).path, tree_.node(child).path, child);
    // A shorter minimum of a listed class takes its node's place, unless the
    // node has been expanded: its children project onto the path it has.
    auto improve = [&](int cls, const Path& opt) {
        const int nid = nodeOfClass[cls];
        if (nid < 0)
            return;
        MinimumNode& n = tree_.node(nid);
        const double cost = c.length(opt);
        if (cost >= n.cost || n.expansions > 0 || !n.children.empty() ||
            cycles(*scene_, c, opt) != n.cycling)
            return;
        n.path = opt;
        n.cost = cost;
        e.firstListed.erase(std::remove(e.firstListed.begin(), e.firstListed.end(), nid),
                            e.firstListed.end());
        if (std::find(result.improved.begin(), result.improved.end(), nid) == result.improved.end())
            result.improved.push_back(nid);
    };
    // A candidate of a first minimum's class in a round or the last search,
    // on a planar level: the class screens in the next searches too, as the
    // minimum this search would have listed without first searches would.
    auto rejoined = [&](int cls) {
        const int nid = nodeOfClass[cls];
        if (first || !planar || nid < 0 || !firstListed(nid))
            return;
        e.firstListed.erase(std::find(e.firstListed.begin(), e.firstListed.end(), nid));
    };
    // A first search skips, on planar levels, the routes that wind as a
    // known minimum does too: it would mostly optimize them into that
    // minimum, and the rounds after test them in full. There that screen
    // holds every route the straight rungs would screen (their test needs
    // the windings to agree), so it is the whole screen.
    auto isKnown = [&](const Path& p) { return known.containsByStraightRungs(p); };
    // Projection test: the minimum, projected, must deform into the parent.
    auto projected = [&](const Path& p) {
        const LevelContext& base = *contexts_[k - 1];
        Path proj;
        for (const auto& x : p) {
            std::vector<double> y(base.level().reals());
            bundle_->project(k - 1, x.data(), y.data());
            proj.push_back(std::move(y));
        }
        return proj;
    };
    // A copy: candidates are judged on another thread while minima are added
    // to the tree here.
    const Path parentPath = tree_.node(id).path;
    auto projectsOntoParent = [&](const Path& p) {
        if (k == 0)
            return true;
        const LevelContext& base = *contexts_[k - 1];
        return deformable(base, projected(p), parentPath, 48, params_.biasFactor * base.measure());
    };
    // A route whose projection winds otherwise than the parent cannot
    // deform into it, nor can its minimum (windings are invariants of a
    // class, and the projection test's tube is far thinner than the robots):
    // certain, and cheap enough to skip such routes before optimizing them.
    const Windings parentWindings =
        k > 0 ? windings(*scene_, *contexts_[k - 1], tree_.node(id).path) : Windings{};
    auto offParent = [&](const Path& p) {
        return k > 0 &&
               windingsDiffer(windings(*scene_, *contexts_[k - 1], projected(p)), parentWindings);
    };
    // Optimizes one candidate; empty when it is rejected.
    auto process = [&](const Path& raw, unsigned long seed,
                       const ob::PlannerTerminationCondition& stop) -> Path {
        Path opt = optimizer.optimize(raw, seed, stop);
        // Stopped part way (cancelled, or the time cap): not a fixed point of
        // the optimizer, so not a minimum, however valid the path is.
        if (opt.empty() || stop || !projectsOntoParent(opt))
            return {};
        return opt;
    };
    // Routes that deform into a known minimum are skipped before
    // optimizing: they are cheap to test and would only come back as that
    // minimum. Only optimized candidates count against the cap, so a roadmap
    // with many variants of one route still reaches its other routes.
    const int maxRoutes = early             ? 0
                          : first && planar ? kFirstRoutes
                                            : 50 * params_.minimaPerExpansion;
    int routes = 0;
    // Routes come about cheapest first (via-edge routes, then Yen's), so the
    // first is the shortest; longer ones than kRoundRouteSlack times it wait
    // for the last round, where they come after the shorter ones, then those
    // earlier rounds left. In a first search the shortest route of each
    // winding signature is optimized however long it is: certainly of a
    // class not listed, its minimum is listed as soon as the roadmap holds
    // it, unless it costs far more than those listed (below). Waiting, the
    // Bhattacharya square's fourth class, whose routes stay 1.7 times the
    // shortest until the roadmap nears saturation, came at the last search.
    double shortest = -1.0;
    bool beyondSlack = false;  // of the route nextRoute returned last
    std::vector<Path> longer;
    size_t nextLonger = 0, nextDeferred = 0;
    // First the shortest route of each winding signature (planar levels):
    // certainly distinct classes, which Yen's variants would crowd out. One
    // signature alone tells nothing, and its route is the shortest, which
    // the via-edge routes begin with anyway.
    const WindingRoutes windingRoutes(
        *scene_, e.sparse.graph(), e.sparse.start(), e.sparse.goal(),
        params_.showCycling ? std::numeric_limits<double>::infinity() : kCyclingWinding);
    size_t nextWinding = windingRoutes.routes().size() > 1 ? 0 : windingRoutes.routes().size();
    // Then, in first searches on a planar level until one has tried them
    // (mostly the one at the join), routes of fresh tree searches
    // (treeRoute): at the join the roadmap often holds one class's routes
    // only, and the next class waited for the samples to double (the
    // crossing disks' second class, seeds 1-8: at the join with 2 of them,
    // with all 8 so). At every first search, the Solovey tee's (321) full
    // level listed other cheap classes early, and with seed 5 they filled
    // the N places where the way with disk 3 deepest in the stem had been
    // listed (both ways with 18 of seeds 1-20 instead of 19; 19 so).
    // An early search's routes are all the tree searches' (two, as it
    // optimizes two candidates), toward targets about the selected minimum.
    int treeRoutesLeft = early                                  ? kFirstCandidates
                         : first && planar && e.treeRoutes == 0 ? kFirstTreeRoutes
                                                                : 0;
    auto nextRoute = [&]() -> std::optional<Path> {
        while (routes < maxRoutes) {
            const bool ofSignature = nextWinding < windingRoutes.routes().size();
            const auto v = ofSignature ? windingRoutes.routes()[nextWinding++] : paths.next();
            if (v.empty())
                break;
            ++routes;
            Path raw = e.sparse.graph().toPath(v);
            const double length = c.length(raw);
            if (shortest < 0.0)
                shortest = length;
            beyondSlack = length > kRoundRouteSlack * shortest;
            if (!beyondSlack || (first && ofSignature))
                return raw;
            if (lastRound)
                longer.push_back(std::move(raw));
            else if (search == Search::Round && e.deferred.size() < static_cast<size_t>(maxRoutes))
                e.deferred.push_back(std::move(raw));
        }
        while (treeRoutesLeft > 0 && !cancel) {
            --treeRoutesLeft;
            Path raw = treeRoute(e, id, early, cancel);
            if (raw.empty())
                continue;
            beyondSlack = true;  // a detour, maybe: listed only within the slack
            return raw;
        }
        if (nextLonger < longer.size())
            return std::move(longer[nextLonger++]);
        if (lastRound && nextDeferred < e.deferred.size())
            return e.deferred[nextDeferred++];
        return std::nullopt;
    };
    // The cheapest minimum listed under this parent (infinite while none is).
    auto cheapestListed = [&] {
        double least = std::numeric_limits<double>::infinity();
        for (int child : tree_.node(id).children)
            least = std::min(least, tree_.node(child).cost);
        return least;
    };
    int added = 0;
    bool exhausted = false;
    while (added < wanted && optimized < maxCandidates && sinceNew < idleCandidates && !exhausted &&
           !cancel) {
        // Two candidates at a time, one per core; results are used in order,
        // so the tree does not depend on which thread finished first.
        std::vector<Path> raws;
        std::vector<bool> longRoute;        // raws[i] is a signature's route beyond the slack
        std::vector<Windings> rawWindings;  // a first search's pair: two windings
        while (raws.size() < 2 && !cancel) {
            std::optional<Path> raw = nextRoute();
            if (!raw) {
                exhausted = true;
                break;
            }
            // An early search's two routes are one when the lift they start
            // from is valid all along (Explorer::treeRoute): optimized once.
            if (offParent(*raw) || (early && !raws.empty() && *raw == raws.back()))
                continue;
            if (first && planar) {
                // One windings per route: the screen, then the pair's. A
                // tree's route too: screened by the class test where it
                // winds as a known minimum does, and at every first search,
                // tree routes listed the tee's (321) full-level second class
                // sooner (bench medians of 10 seeds: 0.058 s against
                // 0.288 s), but lost seed 5's way as above.
                Windings w = windings(*scene_, c, *raw);
                if (known.sharesWindings(w) ||
                    std::any_of(rawWindings.begin(), rawWindings.end(),
                                [&](const Windings& o) { return !windingsDiffer(w, o); }))
                    continue;
                rawWindings.push_back(std::move(w));
            } else if (isKnown(*raw)) {
                continue;
            }
            raws.push_back(std::move(*raw));
            longRoute.push_back(first && beyondSlack);
        }
        if (raws.empty())
            break;
        // First searches count their own seeds: the later searches'
        // candidates get the seeds they would get without them.
        std::vector<unsigned long> seeds;
        for (size_t i = 0; i < raws.size(); ++i) {
            int& tried = first ? e.firstTried : e.candidatesTried;
            seeds.push_back(
                (first ? 2000003ul : 1000003ul) * static_cast<unsigned long>(tried + 1) + id);
            ++tried;
            ++result.candidates;
            ++optimized;
            ++sinceNew;
        }
        // Candidates of no known class are polished before they are listed,
        // each seeded by the id it gets if it is listed.
        auto polishSeed = [&](size_t i) {
            return 7919ul * static_cast<unsigned long>(tree_.size() + i + 1);
        };
        // The second candidate is optimized on the other core and, if it is
        // of no class known as the pair began (a copy of `known` judges it
        // there), polished there too, while the first is judged, polished
        // and listed here: a search's first minimum does not wait for its
        // partner. Seeds and decisions are those of taking both in step, so
        // the tree does not depend on which thread finishes first.
        // Once the first has made the search's last minimum, the partner's
        // is not used: it stops then.
        std::future<std::pair<Path, Path>> partner;
        std::atomic<bool> partnerUnused{false};
        const ob::PlannerTerminationCondition partnerStop = ob::plannerOrTerminationCondition(
            cancel, ob::PlannerTerminationCondition([&] { return partnerUnused.load(); }));
        if (raws.size() > 1)
            partner = std::async(std::launch::async,
                                 [&, then = known, seed = seeds[1], polishWith = polishSeed(1)] {
                                     Path opt = process(raws[1], seed, partnerStop), taut;
                                     if (!opt.empty() && then.find(opt) < 0)
                                         taut = optimizer.polish(opt, polishWith, partnerStop);
                                     return std::pair<Path, Path>(std::move(opt), std::move(taut));
                                 });
        for (size_t i = 0; i < raws.size(); ++i) {
            Path opt, polished;
            if (i == 0) {
                opt = process(raws[0], seeds[0], cancel);
            } else {
                partnerUnused = added >= wanted;
                std::tie(opt, polished) = partner.get();
            }
            if (opt.empty() || added >= wanted)
                continue;
            if (const int cls = known.find(opt); cls >= 0) {
                rejoined(cls);
                // A shorter member is the class's listed path from now on:
                // later candidates are tested against it too, polished or
                // not (it was no member of `polishedKnown`, and a fold that
                // did not deform into the old path was listed beside it).
                if (known.addVariant(cls, opt)) {
                    polishedKnown.addVariant(cls, opt);
                    improve(cls, opt);
                }
                continue;
            }
            if (cancel)
                continue;  // polishing was cut short
            if (polished.empty())
                polished = optimizer.polish(opt, polishSeed(i), cancel);
            const Path& taut = polished;
            if (const int cls = polishedKnown.find(taut); cls >= 0) {
                rejoined(cls);
                known.addVariant(cls, opt);
                if (polishedKnown.addVariant(cls, taut))
                    improve(cls, taut);
                continue;
            }
            const bool loops = cycles(*scene_, c, taut);
            if (loops && !params_.showCycling) {
                addClass(opt, taut, -1);  // hidden, but its variants need no optimizing
                e.hidden.push_back(taut);
                ++result.cyclingHidden;
                sinceNew = 0;
                continue;
            }
            const double cost = c.length(taut);
            // A long route's minimum may be a poor member of a class that a
            // shorter route holds too, and stall where that one would not
            // deform into it (the Bhattacharya square, seed 11: a 2.81
            // minimum, then a 1.85 member of its windings listed beside it).
            // Listed now only if its cost is within the slack of the
            // cheapest minimum listed; else left to the later searches,
            // unscreened.
            if (longRoute[i] && cost > kRoundRouteSlack * cheapestListed())
                continue;
            const double t =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
            const int nid = tree_.add(id, k, taut, cost, t, e.samples);
            tree_.node(nid).cycling = loops;
            if (first)
                e.firstListed.push_back(nid);
            addClass(opt, taut, nid);
            result.added.push_back(nid);
            ++added;
            sinceNew = 0;
            if (onMinimum)
                onMinimum(nid);
        }
    }
}

}  // namespace mex
