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
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace terraplan
{
    namespace ompl_ext
    {
        namespace detail
        {
            struct LatticeCells;
            namespace niaco
            {
                struct Workspace;
                struct Settings;
                struct ColonyResult;
            }  // namespace niaco
        }      // namespace detail

        OMPL_CLASS_FORWARD(NIACO);

        /** \brief NIACO, an improved ant colony planner, on the 8-connected lattice of the space's
            cells with the objective's exact edge costs (its lattice view, as the grid planners use;
            an objective without one makes setup() throw ompl::Exception).

            The Ant Colony System with NIACO's schedules (greedy-choice probability, evaporation,
            deposit) and backtracking out of dead ends, plus ours: an eta that also follows the road
            network, a dead-end penalty, and an exact A* in a corridor around each new best path.
            Anytime; solve() without clear() resumes the colony. Same seed, any thread count: same
            path. Formulas, parameters, defaults and working memory: docs/niaco.md.

            M. Dorigo and L. M. Gambardella, Ant colony system: a cooperative learning approach to
            the traveling salesman problem, IEEE Transactions on Evolutionary Computation 1(1),
            53-66, 1997. Comparison of Path Planning Algorithms for Autonomous Vehicle Navigation
            Using Satellite and Airborne LiDAR Data (paper/, sections III.B and III.C), after its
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
            /** \brief Steps per ant (0: automatic, see docs/niaco.md). */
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
            /** \brief The lattice's cells (origin 0, 0: checked by setup()). */
            detail::LatticeCells cells() const;
            /** \brief The parameters, as the colony reads them. */
            detail::niaco::Settings settings() const;
            /** \brief The goal-side flood (hop counts, reachable cells) of the goal cells in ws_; the
                status that ends the solve when it is stopped or cannot reach \e start. */
            std::optional<ompl::base::PlannerStatus> floodFromGoals(objectives::CellIndex start,
                                                                    const ompl::base::PlannerTerminationCondition &ptc);
            /** \brief Whether a solve from \e start continues the colony of the last one. */
            bool resumes(objectives::CellIndex start) const;
            /** \brief Run (or resume) the colony from \e start towards the goals marked in ws_. */
            detail::niaco::ColonyResult runColony(objectives::CellIndex start,
                                                  const std::vector<std::pair<int, int>> &goalXY,
                                                  const ompl::base::PlannerTerminationCondition &ptc);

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
            std::unique_ptr<detail::niaco::Workspace> ws_;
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
