#ifndef TERRAPLAN_OMPL_EXT_NIACO_H
#define TERRAPLAN_OMPL_EXT_NIACO_H

#include <terraplan/objectives/LatticeView.h>
#include <terraplan/ompl_ext/StatusReason.h>

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            struct LatticeCells;
        }

        OMPL_CLASS_FORWARD(NIACO);

        /** \brief NIACO, an improved ant colony planner, on the 8-connected lattice of the space's
            cells with the objective's exact edge costs (the lattice view the grid planners use;
            an objective without one makes setup() throw ompl::Exception).

            Frame: the Ant Colony System (ACS). Ant k at cell i moves to the unvisited neighbour j
            (edges(i), tabu excluded) with the pseudo-random proportional rule: with probability
            q0(t) the j maximising tau_j^alpha eta_ij^beta, otherwise j sampled in proportion to
            it. Pheromone is one float per cell (for moving into it).
            - eta_ij = h1 / (r_ij + h1), r_ij = max(0, min(c_ij + h(j) - h(i),
              c_ij + h1 (hop(j) - hop(i)))) [ours]: c_ij the objective's exact edge cost (on
              terrain it carries the slope factor, which is how elevation enters), h the kernel's
              admissible heuristic to the goal (min over goal cells), h1 the heuristic of one
              orthogonal step, hop(j) the fewest lattice edges from j to a goal cell (a goal-side
              breadth-first flood over the edges followed backwards, so it respects one-way
              edges; unweighted, i.e. topological, not the cost optimum). Both terms are reduced
              costs of the step (0 for a cheapest step straight at the goal, resp. one hop closer
              along the road network); taking the smaller keeps the straight-line pull in the open
              and adds the network's pull out of pockets whose straight line to the goal is
              blocked. eta is in (0, 1]. Cells without a hop count (no goal reachable from them)
              are never entered. [ours; the plain straight-line eta left 3D query 1 at 1.54 x
              the optimum, hops alone 2D query 3 at 1.9 x]
            - tau0 = 1 / (n_reach C_greedy), n_reach the cells with a hop count, C_greedy
              the cost of the first ant's path (q0 = 1, uniform pheromone) [ACS].
            - Local update on each move: tau_j <- (1 - xi) tau_j + xi tau0, xi = local_rho [ACS];
              applied at the end of the iteration in ant order so the ants of an iteration are
              independent (deterministic with any thread count) [chosen].
            NIACO changes [paper: named in words; the formulas below are ours]:
            - q0(t) = q0_start + (q0_end - q0_start) t / (T - 1), t = 0..T-1, T = iterations: greedy
              early, more exploratory late.
            - Evaporation on every cell each iteration: tau <- max(tau0, (1 - rho(t)) tau), with
              rho(0) = rho_start, rho(t+1) = max(rho_min, 0.95 rho(t)) (floored recursion; the
              floor tau0 keeps every cell selectable, as in MAX-MIN ant systems).
            - Deposit along the best-so-far path: tau_j <- tau_j + rho(t) dtau(t),
              dtau(t) = deposit (1 - t / (2T)) / (n_reach C_best), decreasing with t and
              proportional to 1 / C_best (C_best its cost under the objective); deposit is thus
              in units of tau0 C_greedy.
            - Dead ends: a per-ant tabu (visit stamps) plus backtracking: an ant with no unvisited
              neighbour steps back; the walk is therefore the chronological loop erasure of all its
              moves (backtracked cells leave the path). A step cap bounds each ant (forward and
              back steps; 0 = auto: 3 x the first ant's steps + 1000) [chosen].
            - Dead-end penalty: cells an ant backtracked out of get tau <- max(1e-6 tau0,
              dead_penalty tau) at the end of the iteration, so later ants learn to avoid the pockets
              the goal-directed eta leads into; evaporation's floor tau0 applies only to cells above
              it [chosen].
            - Corridor refinement [ours]: whenever the best-so-far path improves (and after the
              greedy first ant), the grid planners' exact A* (the search core of GridAStar) over the
              reachable cells within Chebyshev distance refine_radius of it; the
              result replaces the best path if cheaper, and so receives the deposit. A local
              search in the ACO sense (cf. ACS with 3-opt): the ants choose the route, the
              corridor removes the detours that tabu and backtracking force on them (crossings of
              isolated expensive cells on the paper 3D query 3 left it at 1.87 x the optimum;
              with the refinement ~1.00 x). refine_radius 0 restores the plain colony.
            - Anytime: the best path so far is kept and returned (an exact solution: it reaches
              the goal) when the iterations end or the termination condition fires. A solve()
              without clear() on the same start and goal cells resumes the colony: its pheromone,
              best path, evaporation rate and random streams carry on for another T iterations
              (q0 and the deposit stay at the ends of their schedules), so the cost never gets
              worse; an unimproved best path is not added to the problem definition again.
            Defaults [chosen, sized for ~1 s on 1024 x 1024 road maps]: ants 12, iterations 40,
            alpha 2, beta 3, q0 0.98 -> 0.7, rho 0.3 -> 0.05, local_rho 0.1, deposit 4,
            dead_penalty 0.1, refine_radius 8,
            step_cap 0 (auto), threads 1, seed 0 (draw from ompl::RNG).

            Random numbers: one 64-bit seed per solve (the seed parameter, or drawn from an
            ompl::RNG member); ant k of iteration t uses a SplitMix64 stream of (seed, t, k).

            Working memory: 4 bytes (pheromone) + 4 bytes (hop count) + 4 bytes (flood queue) +
            1 byte (reachability/goal flags) + 5 bytes (the corridor search's flags and bounds, only
            when refine_radius > 0) per cell, plus its queue,
            4 bytes per cell and thread (tabu stamps) and the ants' paths; see memoryBytes().

            M. Dorigo and L. M. Gambardella, Ant colony system: a cooperative learning approach to
            the traveling salesman problem, IEEE Transactions on Evolutionary Computation 1(1),
            53-66, 1997.
            Comparison of Path Planning Algorithms for Autonomous Vehicle Navigation Using
            Satellite and Airborne LiDAR Data (paper/, sections III.B and III.C), after its
            reference [8] (NIACO). */
        class NIACO : public ompl::base::Planner, public StatusReason
        {
        public:
            /** \brief A NIACO planner for \e si. */
            explicit NIACO(const ompl::base::SpaceInformationPtr &si);
            ~NIACO() override;

            /** \brief Get the objective's lattice view; fails (OMPL_ERROR) when it has none. */
            void setup() override;
            using ompl::base::Planner::solve;  // keep solve(double seconds) visible
            /** \brief Run the colony until the iterations end or \e ptc fires. */
            ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
            /** \brief Forget the last run (calls Planner::clear()). */
            void clear() override;
            /** \brief Planner data: start, goal and best-path vertices and edges (weights: their
                costs), the run's figures as properties. */
            void getPlannerData(ompl::base::PlannerData &data) const override;

            /** \brief Ants per iteration. */
            void setAnts(unsigned n);
            /** \brief Ants per iteration. */
            unsigned getAnts() const { return ants_; }
            /** \brief Iterations T per solve (also the length of the q0 and deposit schedules). */
            void setIterations(unsigned n);
            /** \brief Iterations T per solve. */
            unsigned getIterations() const { return iterations_; }
            /** \brief Pheromone exponent. */
            void setAlpha(double a);
            /** \brief Pheromone exponent. */
            double getAlpha() const { return alpha_; }
            /** \brief Heuristic exponent. */
            void setBeta(double b);
            /** \brief Heuristic exponent. */
            double getBeta() const { return beta_; }
            /** \brief Greedy-choice probability at the first iteration. */
            void setQ0Start(double q);
            /** \brief Greedy-choice probability at the first iteration. */
            double getQ0Start() const { return q0Start_; }
            /** \brief Greedy-choice probability at the last iteration. */
            void setQ0End(double q);
            /** \brief Greedy-choice probability at the last iteration. */
            double getQ0End() const { return q0End_; }
            /** \brief Evaporation rate at the first iteration. */
            void setRhoStart(double r);
            /** \brief Evaporation rate at the first iteration. */
            double getRhoStart() const { return rhoStart_; }
            /** \brief Floor of the evaporation rate. */
            void setRhoMin(double r);
            /** \brief Floor of the evaporation rate. */
            double getRhoMin() const { return rhoMin_; }
            /** \brief ACS local update rate xi. */
            void setLocalRho(double r);
            /** \brief ACS local update rate xi. */
            double getLocalRho() const { return localRho_; }
            /** \brief Deposit scale Q (in units of tau0 C_greedy). */
            void setDeposit(double q);
            /** \brief Deposit scale Q. */
            double getDeposit() const { return deposit_; }
            /** \brief Factor on the pheromone of a cell an ant backtracked out of (1: no penalty). */
            void setDeadPenalty(double f);
            /** \brief Factor on the pheromone of a dead-end cell. */
            double getDeadPenalty() const { return deadPenalty_; }
            /** \brief Corridor half-width [cells] of the refinement of a new best path (0: off). */
            void setRefineRadius(unsigned r) { refineRadius_ = r; }
            /** \brief Corridor half-width of the refinement (0: off). */
            unsigned getRefineRadius() const { return refineRadius_; }
            /** \brief Steps per ant (0: automatic, see the class comment). */
            void setStepCap(unsigned n) { stepCap_ = n; }
            /** \brief Steps per ant (0: automatic). */
            unsigned getStepCap() const { return stepCap_; }
            /** \brief Worker threads for the ants of an iteration (the result does not depend on it). */
            void setThreads(unsigned n);
            /** \brief Worker threads. */
            unsigned getThreads() const { return threads_; }
            /** \brief Seed of the next solves (0: draw one from ompl::RNG per solve). */
            void setSeed(unsigned s) { seed_ = s; }
            /** \brief Seed of the next solves (0: draw from ompl::RNG). */
            unsigned getSeed() const { return seed_; }

            /** \brief Iterations completed by the last solve(). */
            std::uint64_t iterations() const { return iterationsDone_.load(); }
            /** \brief Ants walked by the last solve() (the first, greedy ant included). */
            std::uint64_t antsWalked() const { return antsDone_.load(); }
            /** \brief Cost of the best path so far (infinity if none); safe from any thread. */
            double bestCost() const { return bestCost_.load(); }
            /** \brief The planner's own working memory in bytes (pheromone, hops, flags, queue, corridor, tabu, paths).
             */
            std::size_t memoryBytes() const { return memoryBytes_.load(); }
            /** \brief Why the last solve() aborted: "goal unreachable" (the goal-side flood does not
                reach the start), or the objective has no lattice view. */
            std::string statusReason() const override { return reason_; }

        private:
            struct Workspace;

            /** \brief The lattice's cells (origin 0, 0: checked by setup()). */
            detail::LatticeCells cells() const;

            unsigned ants_{12};
            unsigned iterations_{40};
            double alpha_{2.0};
            double beta_{3.0};
            double q0Start_{0.98};
            double q0End_{0.7};
            double rhoStart_{0.3};
            double rhoMin_{0.05};
            double localRho_{0.1};
            double deposit_{4.0};
            double deadPenalty_{0.1};
            unsigned refineRadius_{8};
            unsigned stepCap_{0};
            unsigned threads_{1};
            unsigned seed_{0};

            int width_{0}, height_{0};
            objectives::LatticeViewPtr lattice_;
            ompl::RNG rng_;
            std::unique_ptr<Workspace> ws_;
            std::atomic<std::uint64_t> iterationsDone_{0};
            std::atomic<std::uint64_t> antsDone_{0};
            std::atomic<double> bestCost_;
            std::atomic<std::size_t> memoryBytes_{0};
            std::string reason_;                          ///< why the last solve() aborted
            ompl::geometric::PathGeometricPtr lastPath_;  ///< the last solution added
        };
    }  // namespace ompl_ext
}  // namespace terraplan

#endif
