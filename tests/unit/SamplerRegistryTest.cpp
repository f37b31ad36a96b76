// The maneuver-sampler registry: names, lazy construction, the catalog, and DIRT's "maneuver_sampler" on top of it.
#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/samplers/ManeuverSamplerRegistry.h"

#include <gtest/gtest.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <memory>
#include <string>
#include <vector>

namespace oc = ompl::control;
using namespace ompl_dirt;

namespace
{
    ManeuverSamplerAllocator randomAllocator()
    {
        return [](const oc::SpaceInformation *si) -> ManeuverSamplerPtr {
            return std::make_shared<RandomManeuverSampler>(si);
        };
    }

    std::vector<std::string> catalogNames()
    {
        std::vector<std::string> names;
        for (const SamplerDescription &sampler : samplerCatalog())
            names.push_back(sampler.name);
        return names;
    }
}  // namespace

TEST(SamplerRegistry, EveryRegistryHasTheRandomSampler)
{
    const ManeuverSamplerRegistry registry;
    EXPECT_EQ(ManeuverSamplerRegistry::randomSamplerName(), "random");
    EXPECT_EQ(registry.names(), std::vector<std::string>{"random"});
    EXPECT_EQ(registry.label("random"), "Random");
    EXPECT_TRUE(static_cast<bool>(registry.allocator("random")));
}

TEST(SamplerRegistry, NamesAreLabelsInLowerCase)
{
    EXPECT_EQ(ManeuverSamplerRegistry::nameOf("FC-Exploit"), "fc-exploit");
    ManeuverSamplerRegistry registry;
    registry.add("Mine", "a test sampler", [] { return randomAllocator(); });
    EXPECT_TRUE(registry.contains("mine"));
    EXPECT_FALSE(registry.contains("Mine"));
    EXPECT_EQ(registry.label("mine"), "Mine");
    EXPECT_EQ(registry.description("mine"), "a test sampler");
    EXPECT_EQ(registry.nameList(), "random, mine");
}

TEST(SamplerRegistry, UnknownNamesListTheKnownOnes)
{
    const ManeuverSamplerRegistry registry;
    try
    {
        registry.allocator("nope");
        FAIL() << "no exception";
    }
    catch (const ompl::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("'nope' (registered: random)"), std::string::npos) << e.what();
    }
    EXPECT_THROW(registry.label("nope"), ompl::Exception);
}

TEST(SamplerRegistry, FactoriesRunOnFirstUseOnceForAllCopies)
{
    ManeuverSamplerRegistry registry;
    auto made = std::make_shared<int>(0);
    registry.add("Counted", "", [made] {
        ++*made;
        return randomAllocator();
    });
    const ManeuverSamplerRegistry copy = registry;
    EXPECT_EQ(*made, 0);
    copy.allocator("counted");
    registry.allocator("counted");
    EXPECT_EQ(*made, 1);
}

TEST(SamplerRegistry, AFailedFactoryIsAskedAgain)
{
    ManeuverSamplerRegistry registry;
    auto calls = std::make_shared<int>(0);
    registry.add("Flaky", "", [calls]() -> ManeuverSamplerAllocator {
        if (++*calls == 1)
            throw std::runtime_error("not yet");
        return randomAllocator();
    });
    EXPECT_THROW(registry.allocator("flaky"), std::runtime_error);
    EXPECT_TRUE(static_cast<bool>(registry.allocator("flaky")));
    EXPECT_EQ(*calls, 2);
}

TEST(SamplerRegistry, BadEntriesAreRefused)
{
    ManeuverSamplerRegistry registry;
    EXPECT_THROW(registry.add("", "", [] { return randomAllocator(); }), ompl::Exception);
    EXPECT_THROW(registry.add("Empty", "", {}), ompl::Exception);
    registry.add("Null", "", [] { return ManeuverSamplerAllocator(); });
    EXPECT_THROW(registry.allocator("null"), ompl::Exception);
}

TEST(SamplerCatalog, ListsEverySamplerOnce)
{
    EXPECT_EQ(catalogNames(),
              (std::vector<std::string>{"random", "curated", "fc-exploit", "fc-all", "conv-exploit", "conv-all",
                                        "fc-exploit-screened", "fc-all-screened", "conv-exploit-screened",
                                        "conv-all-screened"}));
    EXPECT_EQ(samplerCatalogNames(), "random, curated, fc-exploit, fc-all, conv-exploit, conv-all, "
                                     "fc-exploit-screened, fc-all-screened, conv-exploit-screened, conv-all-screened");
    for (const SamplerDescription &sampler : samplerCatalog())
    {
        EXPECT_EQ(ManeuverSamplerRegistry::nameOf(sampler.label), sampler.name);
        EXPECT_FALSE(sampler.description.empty()) << sampler.name;
        EXPECT_EQ(sampler.learned, sampler.name != "random" && sampler.name != "curated") << sampler.name;
    }
}

TEST(SamplerCatalog, ATreadedRegistryLoadsAModelOnlyWhenItsSamplerIsUsed)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const TreadedVehicleProblem problem(defaultWorld("Greedy"));
    const ManeuverSamplerRegistry registry =
        treadedSamplerRegistry(problem, LearnedModels::fromDirectory("/nonexistent/models"));
    EXPECT_EQ(registry.names(), catalogNames());
    // Neither needs a model, so the missing directory does not matter.
    const ManeuverSamplerPtr curated = registry.allocator("curated")(problem.spaceInformation().get());
    EXPECT_EQ(curated->name(), registry.label("curated"));
    EXPECT_THROW(registry.allocator("fc-all"), ModelFileError);

    const ManeuverSamplerRegistry shipped =
        treadedSamplerRegistry(problem, LearnedModels::fromDirectory(std::string(OMPL_DIRT_SOURCE_DIR) + "/models"));
    for (const char *name : {"fc-exploit", "conv-all"})
        EXPECT_EQ(shipped.allocator(name)(problem.spaceInformation().get())->name(), shipped.label(name));
}

TEST(SamplerCatalog, ALearnedSamplerWithoutAModelIsAClearError)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const TreadedVehicleProblem problem(defaultWorld("Greedy"));
    const ManeuverSamplerRegistry registry = treadedSamplerRegistry(problem);
    try
    {
        registry.allocator("conv-exploit");
        FAIL() << "no exception";
    }
    catch (const ompl::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("needs a Conv model"), std::string::npos) << e.what();
    }
}

TEST(SamplerCatalog, DirtSelectsFromItsRegistry)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const TreadedVehicleProblem problem(defaultWorld("Greedy"));
    const auto dirt = makeDirt(problem);
    EXPECT_EQ(dirt->maneuverSamplerRegistry().names(), catalogNames());
    EXPECT_TRUE(dirt->params().setParam("maneuver_sampler", "curated"));
    EXPECT_EQ(dirt->getManeuverSamplerName(), "curated");
    EXPECT_THROW(dirt->setManeuverSamplerName("fc-all"), ompl::Exception);  // no model given
    EXPECT_EQ(dirt->getManeuverSamplerName(), "curated");

    dirt->registerManeuverSampler("mine", randomAllocator());
    dirt->setManeuverSamplerName("mine");
    EXPECT_EQ(dirt->getManeuverSamplerName(), "mine");
    EXPECT_THROW(dirt->registerManeuverSampler("Mine", randomAllocator()), ompl::Exception);

    dirt->setManeuverSamplerRegistry(ManeuverSamplerRegistry());
    EXPECT_EQ(dirt->getManeuverSamplerName(), "random");
    EXPECT_THROW(dirt->setManeuverSamplerName("curated"), ompl::Exception);
}

TEST(SamplerRegistry, ACopyThatAddsNoLongerSharesItsEntries)
{
    ManeuverSamplerRegistry shared;
    auto made = std::make_shared<int>(0);
    shared.add("Counted", "", [made] {
        ++*made;
        return randomAllocator();
    });
    ManeuverSamplerRegistry copy = shared;
    copy.allocator("counted");
    copy.add("Mine", "", [] { return randomAllocator(); });
    EXPECT_TRUE(copy.contains("mine"));
    EXPECT_FALSE(shared.contains("mine"));
    shared.allocator("counted");  // made before the copy added: still made once
    EXPECT_EQ(*made, 1);
}

TEST(SamplerCatalog, ASamplerRegisteredInOneDirtStaysThere)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const TreadedVehicleProblem problem(defaultWorld("Greedy"));
    const ManeuverSamplerRegistry registry = treadedSamplerRegistry(problem);
    const auto first = makeDirt(problem), second = makeDirt(problem);
    first->setManeuverSamplerRegistry(registry);
    second->setManeuverSamplerRegistry(registry);
    first->registerManeuverSampler("mine", randomAllocator());
    EXPECT_TRUE(first->maneuverSamplerRegistry().contains("mine"));
    EXPECT_FALSE(second->maneuverSamplerRegistry().contains("mine"));
    EXPECT_FALSE(registry.contains("mine"));
}

TEST(SamplerCatalog, ModelsOfADirectoryAreReadOnceForAllCopies)
{
    const LearnedModels models = LearnedModels::fromDirectory(std::string(OMPL_DIRT_SOURCE_DIR) + "/models");
    const LearnedModels copy = models;
    const auto fc = models.model(NetworkArchitecture::FC);
    ASSERT_TRUE(fc);
    EXPECT_EQ(copy.model(NetworkArchitecture::FC), fc);
    EXPECT_NE(copy.model(NetworkArchitecture::Conv), nullptr);
    EXPECT_EQ(LearnedModels{}.model(NetworkArchitecture::Conv), nullptr);
    EXPECT_THROW(LearnedModels::fromDirectory("/nonexistent").model(NetworkArchitecture::FC), ModelFileError);
}
