#include "DirtTree.h"

#include <algorithm>

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace ompl_dirt::dirt
{
    namespace
    {
        /// A released object from `free` when there is one, else a new one from `allocate`, owned by `all`.
        template <class T, class Allocate>
        T *take(std::vector<T *> &all, std::vector<T *> &free, Allocate allocate)
        {
            if (free.empty())
            {
                all.push_back(allocate());
                return all.back();
            }
            T *object = free.back();
            free.pop_back();
            return object;
        }
    }  // namespace

    NodePool::~NodePool()
    {
        for (ob::State *s : states_)
            si_->freeState(s);
        for (oc::Control *c : controls_)
            si_->freeControl(c);
    }

    ob::State *NodePool::takeState()
    {
        return take(states_, freeStates_, [this] { return si_->allocState(); });
    }

    oc::Control *NodePool::takeControl()
    {
        return take(controls_, freeControls_, [this] { return si_->allocControl(); });
    }

    void NodePool::give(ob::State *s)
    {
        if (s != nullptr)
            freeStates_.push_back(s);
    }

    void NodePool::give(oc::Control *c)
    {
        if (c != nullptr)
            freeControls_.push_back(c);
    }

    void NodePool::give(Candidate &c)
    {
        give(c.end);
        give(c.control);
        c.end = nullptr;
        c.control = nullptr;
    }

    Node *NodePool::takeNode()
    {
        Node *n;
        if (freeNodes_.empty())
        {
            nodes_.emplace_back();
            n = &nodes_.back();
        }
        else
        {
            n = freeNodes_.back();
            freeNodes_.pop_back();
        }
        n->state = nullptr;
        n->control = nullptr;
        n->steps = 0;
        n->g = n->h = n->guide = n->radius = n->px = n->py = 0;
        n->dominanceClass = 0;
        n->gridPlace = {};
        n->regionLevel = -1;
        n->parent = nullptr;
        n->blossomUsed = n->inactive = n->onBestPath = n->informedEdge = false;
        n->alive = true;
        ++alive_;
        return n;
    }

    void NodePool::release(Node *n)
    {
        give(n->state);
        give(n->control);
        for (Candidate &c : n->pending)
            give(c);
        n->pending.clear();
        n->children.clear();
        n->state = nullptr;
        n->control = nullptr;
        n->parent = nullptr;
        n->blossomUsed = n->inactive = n->onBestPath = n->alive = n->informedEdge = false;
        freeNodes_.push_back(n);
        --alive_;
    }

    Tree::Tree(const oc::SpaceInformation *si, std::unique_ptr<StateIndex<Node>> index)
      : pool_(si), index_(std::move(index)), planar_(dynamic_cast<const PlanarStateIndex<Node> *>(index_.get()))
    {
        // Regions are planar discs: beside a planar index, with cells of level 0 an eighth of its cells.
        if (planar_ != nullptr)
            regions_ = std::make_unique<RegionIndex<Node>>(planar_->cellSize() / 8.0);
    }

    void Tree::index(Node *node)
    {
        index_->add(node);  // sets px, py
        if (regions_)
            regions_->add(node);
    }

    void Tree::unindex(Node *node)
    {
        index_->remove(node);
        if (regions_)
            regions_->remove(node);
    }

    Node *Tree::addRoot(ob::State *state, double h, double guide, int dominanceClass)
    {
        Node *root = pool_.takeNode();
        root->state = state;
        root->dominanceClass = dominanceClass;
        root->h = h;
        root->guide = guide;
        roots_.push_back(root);
        index(root);
        return root;
    }

    Node *Tree::addChild(Node *parent, Candidate &candidate, double radius, const Neighbours &neighbours, bool pruning)
    {
        Node *child = pool_.takeNode();
        child->state = candidate.end;
        child->control = candidate.control;
        candidate.end = nullptr;
        candidate.control = nullptr;
        child->steps = candidate.steps;
        child->g = parent->g + candidate.cost;
        child->h = candidate.h;
        child->guide = candidate.guide;
        child->radius = radius;
        child->parent = parent;
        child->informedEdge = candidate.informed;
        child->dominanceClass = candidate.dominanceClass;
        parent->children.push_back(child);
        maxRadius_ = std::max(maxRadius_, radius);
        // `neighbours` holds every active node whose region could contain the child.
        const double f = child->f();
        for (const auto &[n, d] : neighbours)
        {
            if (!n->alive || n->inactive || n->dominanceClass != child->dominanceClass || !(f < n->f()))
                continue;
            if (d < n->radius)
            {
                n->radius = d;
                if (regions_)
                    regions_->update(n);
            }
            if (pruning && n->radius + d < child->radius)
                deactivate(n);
        }
        index(child);
        return child;
    }

    void Tree::refreshMaxRadius()
    {
        // Every query that uses max_radius looks for regions that could contain a point, so the largest radius of
        // the active nodes answers the same as the largest ever assigned; regions only shrink, and a new node
        // raises the bound in addChild(), so between two refreshes it stays an upper bound.
        double largest = 0.0;
        for (const Node &n : pool_.nodes())
            if (n.alive && !n.inactive)
                largest = std::max(largest, n.radius);
        maxRadius_ = largest;
    }

    void Tree::deactivate(Node *node)
    {
        node->inactive = true;
        unindex(node);
        freeUpwards(node);
    }

    void Tree::free(Node *node)
    {
        if (onFree_)
            onFree_(node);
        pool_.release(node);
        ++freed_;
    }

    void Tree::freeUpwards(Node *node)
    {
        while (node != nullptr && node->parent != nullptr && node->inactive && node->children.empty() &&
               !node->onBestPath)
        {
            Node *parent = node->parent;
            auto &siblings = parent->children;
            siblings.erase(std::find(siblings.begin(), siblings.end(), node));
            free(node);
            node = parent;
        }
    }

    void Tree::freeSubtree(Node *top)
    {
        std::vector<Node *> stack{top};
        while (!stack.empty())
        {
            Node *n = stack.back();
            stack.pop_back();
            stack.insert(stack.end(), n->children.begin(), n->children.end());
            if (!n->inactive)
                unindex(n);
            free(n);
        }
    }

    void Tree::setBestPath(Node *goal)
    {
        Node *previous = bestGoal_;
        for (Node *n = previous; n != nullptr; n = n->parent)
            n->onBestPath = false;
        for (Node *n = goal; n != nullptr; n = n->parent)
            n->onBestPath = true;
        bestGoal_ = goal;
        if (previous != nullptr)
            freeUpwards(previous);
    }

    void Tree::branchAndBound(double bound)
    {
        std::vector<Node *> overBound;
        for (Node &n : pool_.nodes())
            if (n.alive && !n.onBestPath && n.f() > bound &&
                (n.parent == nullptr || n.parent->f() <= bound || n.parent->onBestPath))
                overBound.push_back(&n);
        for (Node *n : overBound)
        {
            Node *parent = n->parent;
            if (parent == nullptr)
            {
                // A root is never removed, but one over the bound (another root holds the best path) can lead to
                // nothing better: its subtree goes and it stops being selectable.
                for (Node *child : n->children)
                    freeSubtree(child);
                n->children.clear();
                if (!n->inactive)
                {
                    n->inactive = true;
                    unindex(n);
                }
                continue;
            }
            auto &siblings = parent->children;
            siblings.erase(std::find(siblings.begin(), siblings.end(), n));
            freeSubtree(n);
            freeUpwards(parent);
        }
    }

    std::size_t Tree::reachableSize() const
    {
        std::size_t count = 0;
        std::vector<const Node *> stack(roots_.begin(), roots_.end());
        while (!stack.empty())
        {
            const Node *n = stack.back();
            stack.pop_back();
            ++count;
            stack.insert(stack.end(), n->children.begin(), n->children.end());
        }
        return count;
    }

    bool Tree::bestPathIntact() const
    {
        if (bestGoal_ == nullptr)
            return true;
        for (const Node *n = bestGoal_; n != nullptr; n = n->parent)
            if (!n->alive || !n->onBestPath ||
                (n->parent == nullptr && std::find(roots_.begin(), roots_.end(), n) == roots_.end()))
                return false;
        return true;
    }
}  // namespace ompl_dirt::dirt
