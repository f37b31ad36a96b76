#pragma once

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerData.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/PlannerData.h>
#include <ompl/control/SpaceInformation.h>

#include <algorithm>
#include <memory>
#include <vector>

namespace ompl_dirt
{
    /// PlannerData vertex tag of nodes that are in the tree but no longer selectable (selectable nodes: 0).
    constexpr int kInactiveVertexTag = 1;

    /**
       Publishes the path from the root of a planner's tree to `node` in the planner's problem definition, with
       its cost in `objective` (PlannerSolution::setOptimized), and hands an exact one to the problem's
       intermediate-solution callback (states from the root to `node`, and the cost). A Node has `state`,
       `control` (the edge from its parent), `steps` (the edge's propagation steps) and `parent` (nullptr at the
       root); the path's states are the nodes' own, so they are exactly the propagated ones.
    */
    template <class Node>
    void publishTreePath(ompl::base::Planner &planner, const ompl::control::SpaceInformation &si, const Node *node,
                         double cost, const ompl::base::OptimizationObjectivePtr &objective, bool approximate,
                         double goalDistance)
    {
        std::vector<const Node *> chain;
        for (const Node *n = node; n != nullptr; n = n->parent)
            chain.push_back(n);
        std::reverse(chain.begin(), chain.end());
        auto path = std::make_shared<ompl::control::PathControl>(planner.getSpaceInformation());
        const double dt = si.getPropagationStepSize();
        for (std::size_t i = 0; i + 1 < chain.size(); ++i)
            path->append(chain[i]->state, chain[i + 1]->control, chain[i + 1]->steps * dt);
        path->append(chain.back()->state);

        ompl::base::PlannerSolution solution(path);
        solution.setPlannerName(planner.getName());
        if (approximate)
            solution.setApproximate(goalDistance);
        solution.setOptimized(objective, ompl::base::Cost(cost),
                              !approximate && objective->isSatisfied(ompl::base::Cost(cost)));
        const ompl::base::ProblemDefinitionPtr &pdef = planner.getProblemDefinition();
        pdef->addSolutionPath(solution);

        if (!approximate && pdef->getIntermediateSolutionCallback())
        {
            std::vector<const ompl::base::State *> states(chain.size());
            std::transform(chain.begin(), chain.end(), states.begin(), [](const Node *n) { return n->state; });
            pdef->getIntermediateSolutionCallback()(&planner, states, ompl::base::Cost(cost));
        }
    }

    /**
       Adds a planner's tree to `data`: every root as a start vertex, every parent-to-child edge with its control
       and duration (steps times the propagation step), and `goal` (nullptr: none) as a goal vertex. A vertex is
       tagged kInactiveVertexTag when `inactive(node)` is true, else 0. A Node has `state`, `control`, `steps` as
       for publishTreePath, and `children`; the roots are visited first, then the tree depth-first.
    */
    template <class Node, class IsInactive>
    void addTreeToPlannerData(ompl::base::PlannerData &data, const ompl::control::SpaceInformation &si,
                              const std::vector<Node *> &roots, const Node *goal, IsInactive inactive)
    {
        const double dt = si.getPropagationStepSize();
        const auto vertex = [&inactive](const Node *n) {
            return ompl::base::PlannerDataVertex(n->state, inactive(n) ? kInactiveVertexTag : 0);
        };
        std::vector<const Node *> stack(roots.begin(), roots.end());
        for (const Node *root : roots)
        {
            data.addStartVertex(vertex(root));
            if (root == goal)
                data.addGoalVertex(vertex(root));
        }
        while (!stack.empty())
        {
            const Node *n = stack.back();
            stack.pop_back();
            for (const Node *c : n->children)
            {
                if (c == goal)
                    data.addGoalVertex(vertex(c));
                data.addEdge(vertex(n), vertex(c), ompl::control::PlannerDataEdgeControl(c->control, c->steps * dt));
                stack.push_back(c);
            }
        }
    }
}  // namespace ompl_dirt
