// `[physics] backend = "ode"` reaches the engine: selection by request, config and preference, the
// config's [physics.NAME] parameters applied, a missing engine named with the config's FILE:LINE.
#include "physics_test_support.hpp"

#include <simox/physics/select_engine.hpp>
#include <simox/plugin/plugin_discovery.hpp>

using namespace simox;

TEST(PhysicsEngineSelection, ConfigChoosesTheEngineAndSetsItsParameters)
{
    plugin::PluginRegistry registry = plugin::discoverPlugins(plugin::Config());
    if (!registry.contains("physics", "ode") || !registry.contains("physics", "bullet"))
        GTEST_SKIP() << "needs both physics plugins, 'bullet' (libbullet-dev) and 'ode' (libode-dev)";
    plugin::Config config;
    EXPECT_EQ(physics::selectEngineName(registry, config), "bullet") << "no config: bullet first";
    config.mergeText("[physics]\nbackend = \"ode\"\n\n[physics.ode]\nposition_gain = 20\nquick_step = true\n",
                     "sim.toml");
    EXPECT_EQ(physics::selectEngineName(registry, config), "ode");
    EXPECT_EQ(physics::selectEngineName(registry, config, "bullet"), "bullet") << "a request wins";
    auto engine = physics::createEngine(registry, config);
    EXPECT_EQ(engine->name(), "ode");
    EXPECT_DOUBLE_EQ(engine->positionGain(), 20.0);
    EXPECT_EQ(std::get<bool>(engine->param("quick_step")), true);
    EXPECT_NO_THROW(config.validate(registry));

    plugin::Config missing;
    missing.mergeText("[physics]\nbackend = \"mujoco\"\n", "other.toml");
    try
    {
        physics::selectEngineName(registry, missing);
        FAIL() << "expected an exception";
    }
    catch (const simox::Exception& e)
    {
        EXPECT_NE(std::string(e.what()).find("other.toml:2: unknown physics backend \"mujoco\"; backends found "
                                             "for physics: "),
                  std::string::npos)
            << e.what();
    }
    plugin::Config badParameter;
    badParameter.mergeText("[physics.bullet]\nposition_gain = -3\n", "bad.toml");
    EXPECT_THROW(physics::createEngine(registry, badParameter, "bullet"), simox::Exception);
}
