#include "ompl_dirt/samplers/ManeuverSamplerRegistry.h"

#include "ompl_dirt/samplers/LearnedManeuverSampler.h"

#include <ompl/util/Exception.h>

#include <algorithm>
#include <cctype>

namespace oc = ompl::control;

namespace ompl_dirt
{
    ManeuverSamplerRegistry::ManeuverSamplerRegistry()
      : mutex_(std::make_shared<std::mutex>()), entries_(std::make_shared<std::vector<Entry>>())
    {
        add(RandomManeuverSampler::kName, "uniform random maneuvers (the paper's DIRT - Random)", [] {
            return [](const oc::SpaceInformation *si) -> ManeuverSamplerPtr {
                return std::make_shared<RandomManeuverSampler>(si);
            };
        });
    }

    const std::string &ManeuverSamplerRegistry::randomSamplerName()
    {
        static const std::string name = nameOf(RandomManeuverSampler::kName);
        return name;
    }

    std::string ManeuverSamplerRegistry::nameOf(const std::string &label)
    {
        std::string name = label;
        std::transform(name.begin(), name.end(), name.begin(),
                       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        return name;
    }

    void ManeuverSamplerRegistry::add(const std::string &label, const std::string &description, Factory factory)
    {
        if (label.empty() || !factory)
            throw ompl::Exception("ManeuverSamplerRegistry: a sampler needs a label and a factory");
        if (entries_.use_count() > 1)
        {
            // Copies share their entries until one of them adds: the others do not see what this one adds.
            const std::lock_guard<std::mutex> lock(*mutex_);
            entries_ = std::make_shared<std::vector<Entry>>(*entries_);
            mutex_ = std::make_shared<std::mutex>();
        }
        const std::lock_guard<std::mutex> lock(*mutex_);
        Entry entry{nameOf(label), label, description, std::move(factory), {}};
        const auto same =
            std::find_if(entries_->begin(), entries_->end(), [&](const Entry &e) { return e.name == entry.name; });
        if (same != entries_->end())
            *same = std::move(entry);
        else
            entries_->push_back(std::move(entry));
    }

    ManeuverSamplerRegistry::Entry *ManeuverSamplerRegistry::findLocked(const std::string &name) const
    {
        for (Entry &entry : *entries_)
            if (entry.name == name)
                return &entry;
        std::string known;
        for (const Entry &entry : *entries_)
            known += (known.empty() ? "" : ", ") + entry.name;
        throw ompl::Exception("unknown maneuver sampler '" + name + "' (registered: " + known + ")");
    }

    bool ManeuverSamplerRegistry::contains(const std::string &name) const
    {
        const std::lock_guard<std::mutex> lock(*mutex_);
        return std::any_of(entries_->begin(), entries_->end(), [&](const Entry &e) { return e.name == name; });
    }

    std::vector<std::string> ManeuverSamplerRegistry::names() const
    {
        const std::lock_guard<std::mutex> lock(*mutex_);
        std::vector<std::string> names;
        for (const Entry &entry : *entries_)
            names.push_back(entry.name);
        return names;
    }

    std::string ManeuverSamplerRegistry::nameList() const
    {
        std::string list;
        for (const std::string &name : names())
            list += (list.empty() ? "" : ", ") + name;
        return list;
    }

    std::string ManeuverSamplerRegistry::label(const std::string &name) const
    {
        const std::lock_guard<std::mutex> lock(*mutex_);
        return findLocked(name)->label;
    }

    std::string ManeuverSamplerRegistry::description(const std::string &name) const
    {
        const std::lock_guard<std::mutex> lock(*mutex_);
        return findLocked(name)->description;
    }

    ManeuverSamplerAllocator ManeuverSamplerRegistry::allocator(const std::string &name) const
    {
        // Made under the lock: two planners asking at once load a model once.
        const std::lock_guard<std::mutex> lock(*mutex_);
        Entry &entry = *findLocked(name);
        if (!entry.made)
        {
            ManeuverSamplerAllocator made = entry.factory();
            if (!made)
                throw ompl::Exception("maneuver sampler '" + name + "' made no allocator");
            entry.made = std::move(made);
        }
        return entry.made;
    }

    namespace
    {
        /// One catalog entry: what --help shows and how the sampler is made for a problem.
        struct CatalogEntry
        {
            SamplerDescription description;
            std::function<ManeuverSamplerAllocator(const SamplerContext &)> make;
        };

        CatalogEntry learnedEntry(NetworkArchitecture architecture, LearnedMode mode, bool screened)
        {
            const std::string label = learnedSamplerLabel(architecture, mode, screened);
            const std::string what = architectureName(architecture) + " network's " +
                                     (mode == LearnedMode::Exploit ? "maneuver as the first of the set, the others "
                                                                     "random"
                                                                   : "maneuvers as the whole set") +
                                     (screened ? ", a network maneuver whose body runs into an occupied cell of "
                                                 "o_local replaced by a random one"
                                               : "");
            LearnedSamplerOptions options;
            options.collisionScreen = screened;
            return {{ManeuverSamplerRegistry::nameOf(label), label, "the " + what, true},
                    [architecture, mode, label, options](const SamplerContext &context) {
                        const auto model = context.model ? context.model(architecture) : nullptr;
                        if (!model)
                            throw ompl::Exception("maneuver sampler '" + ManeuverSamplerRegistry::nameOf(label) +
                                                  "' needs a " + architectureName(architecture) + " model");
                        if (context.si == nullptr || context.world == nullptr)
                            throw ompl::Exception("a learned maneuver sampler needs a space information and a world");
                        return learnedSamplerAllocator(*context.si, *context.world, context.topSpeed, model, mode,
                                                       options);
                    }};
        }

        /// Random comes first; every registry has it (ManeuverSamplerRegistry's constructor).
        const std::vector<CatalogEntry> &catalog()
        {
            static const std::vector<CatalogEntry> entries = [] {
                std::vector<CatalogEntry> list;
                const ManeuverSamplerRegistry plain;
                list.push_back({{ManeuverSamplerRegistry::randomSamplerName(), RandomManeuverSampler::kName,
                                 plain.description(ManeuverSamplerRegistry::randomSamplerName()), false},
                                {}});
                list.push_back(
                    {{ManeuverSamplerRegistry::nameOf(CuratedManeuverSampler::kName), CuratedManeuverSampler::kName,
                      "online curation: exploit + trajectory dispersion from 1000 candidates", false},
                     [](const SamplerContext &context) {
                         return curatedSamplerAllocator(context.heuristic, context.projection);
                     }});
                for (bool screened : {false, true})
                    for (NetworkArchitecture architecture : {NetworkArchitecture::FC, NetworkArchitecture::Conv})
                        for (LearnedMode mode : {LearnedMode::Exploit, LearnedMode::All})
                            list.push_back(learnedEntry(architecture, mode, screened));
                return list;
            }();
            return entries;
        }
    }  // namespace

    const std::vector<SamplerDescription> &samplerCatalog()
    {
        static const std::vector<SamplerDescription> descriptions = [] {
            std::vector<SamplerDescription> list;
            for (const CatalogEntry &entry : catalog())
                list.push_back(entry.description);
            return list;
        }();
        return descriptions;
    }

    std::string samplerCatalogNames()
    {
        std::string list;
        for (const SamplerDescription &description : samplerCatalog())
            list += (list.empty() ? "" : ", ") + description.name;
        return list;
    }

    ManeuverSamplerRegistry makeSamplerRegistry(const SamplerContext &context)
    {
        ManeuverSamplerRegistry registry;
        for (const CatalogEntry &entry : catalog())
            if (entry.make)
                registry.add(entry.description.label, entry.description.description,
                             [make = entry.make, context] { return make(context); });
        return registry;
    }
}  // namespace ompl_dirt
