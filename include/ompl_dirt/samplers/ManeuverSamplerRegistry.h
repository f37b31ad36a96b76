#pragma once

#include "ompl_dirt/learning/ModelFile.h"
#include "ompl_dirt/samplers/CuratedManeuverSampler.h"
#include "ompl_dirt/samplers/ManeuverSampler.h"

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace ompl_dirt
{
    class World;

    /// Maneuver samplers by name: each entry makes its allocator when it is first asked for (a learned sampler's
    /// model is loaded and its world rasterised then, not before), and keeps it. DIRT's "maneuver_sampler" parameter
    /// selects from one; tools list an entry's name and description in their help and put its label in planner names
    /// ("DIRT-" + label). Copies share the entries, and the allocators made, until one of them adds an entry.
    /// Thread-safe, but for add() while the registry is being copied.
    class ManeuverSamplerRegistry
    {
    public:
        /// Makes the allocator; may throw (e.g. ModelFileError for a missing model), and is then asked again next
        /// time.
        using Factory = std::function<ManeuverSamplerAllocator()>;

        /// A registry with the uniform random sampler alone (randomSamplerName()).
        ManeuverSamplerRegistry();

        /// The name of the random sampler every registry has, DIRT's default: "random".
        static const std::string &randomSamplerName();
        /// The name a sampler labelled `label` is selected by: `label` in lower case ("FC-Exploit" ->
        /// "fc-exploit").
        static std::string nameOf(const std::string &label);

        /// Adds (or replaces) the sampler nameOf(label). Throws ompl::Exception for an empty label or factory.
        void add(const std::string &label, const std::string &description, Factory factory);

        bool contains(const std::string &name) const;
        /// The names, in the order added.
        std::vector<std::string> names() const;
        /// "random, curated, ..."
        std::string nameList() const;
        /// The label and the description of `name`; throw ompl::Exception for an unknown name.
        std::string label(const std::string &name) const;
        std::string description(const std::string &name) const;

        /// The allocator of `name`, made on first use. Throws ompl::Exception for an unknown name (listing the
        /// known ones), and what the entry's factory throws.
        ManeuverSamplerAllocator allocator(const std::string &name) const;

    private:
        struct Entry
        {
            std::string name, label, description;
            Factory factory;
            ManeuverSamplerAllocator made;  ///< empty until first asked for
        };
        /// The entry of `name`, the lock held; throws ompl::Exception for an unknown name.
        Entry *findLocked(const std::string &name) const;

        std::shared_ptr<std::mutex> mutex_;
        std::shared_ptr<std::vector<Entry>> entries_;
    };

    /// What the samplers of the catalog (samplerCatalog()) take from a problem. The problem outlives the samplers.
    struct SamplerContext
    {
        const ompl::control::SpaceInformation *si = nullptr;  ///< the learned models are checked against it
        HeuristicFn heuristic;                                ///< the curated sampler's cost-to-go
        WorkspaceProjectionFn projection;                     ///< the curated sampler's trajectory points
        const World *world = nullptr;                         ///< the learned samplers' local maps
        double topSpeed = 0.0;                                ///< v_max (m/s) of the learned samplers' maps
        /// The model of an architecture, asked for when a learned sampler is first used; may throw; nullptr: none.
        std::function<std::shared_ptr<const ManeuverNetworkModel>(NetworkArchitecture)> model;
    };

    /// One sampler of the catalog as a tool's help lists it.
    struct SamplerDescription
    {
        std::string name;         ///< what a plan's sampler and "maneuver_sampler" take: "fc-exploit"
        std::string label;        ///< in planner names: "FC-Exploit"
        std::string description;  ///< one line
        bool learned = false;     ///< needs a model
    };

    /// Every sampler ompl_dirt provides, in the order the tools list them: random, curated, and per network
    /// architecture (FC, Conv) and mode (Exploit, All) a learned one. To add a sampler: its class, and one line in the
    /// catalog (src/samplers/ManeuverSamplerRegistry.cpp).
    const std::vector<SamplerDescription> &samplerCatalog();
    /// The names of samplerCatalog(): "random, curated, fc-exploit, ...".
    std::string samplerCatalogNames();

    /// A registry of the whole catalog for a problem. A learned entry throws ompl::Exception when `context` has no
    /// model for its architecture.
    ManeuverSamplerRegistry makeSamplerRegistry(const SamplerContext &context);
}  // namespace ompl_dirt
