#include "viewer_options.hpp"

#include "numeric_option.hpp"
#include "option_values.hpp"


namespace simox::viewer
{

ViewerOptions parseViewerOptions(const std::vector<std::string>& arguments)
{
    ViewerOptions options;
    for (std::size_t i = 0; i < arguments.size(); ++i)
    {
        const std::string& argument = arguments[i];
        auto value = [&]() -> const std::string&
        {
            if (i + 1 >= arguments.size())
                throw UsageError(argument + " needs a value");
            return arguments[++i];
        };
        if (argument == "--help" || argument == "-h")
            options.help = true;
        else if (argument == "--screenshot")
            options.screenshot = value();
        else if (argument == "--width")
            options.width = tool::parsePixelSize(argument, value(), 16, 8192);
        else if (argument == "--height")
            options.height = tool::parsePixelSize(argument, value(), 16, 8192);
        else if (argument == "--set")
        {
            const auto [node, jointValue] = tool::parseJointAssignment(value());
            options.jointValues.emplace_back(node, static_cast<float>(jointValue));
        }
        else if (argument == "--mode")
            options.settings.drawing.mode = tool::parseVisualizationMode(value());
        else if (argument == "--frames")
            options.settings.drawing.allFrames = true;
        else if (argument == "--grasps")
            options.settings.graspSet = ViewSettings::kAllGraspSets;
        else if (argument == "--hand")
        {
            options.settings.graspSet = ViewSettings::kAllGraspSets;
            options.settings.showHand = true;
        }
        else if (argument == "--camera")
        {
            Eigen::Vector3d eye, center;
            for (int k = 0; k < 3; ++k)
                eye[k] = tool::parseNumberOption("--camera", value());
            for (int k = 0; k < 3; ++k)
                center[k] = tool::parseNumberOption("--camera", value());
            if ((eye - center).norm() < 1e-6)
                throw UsageError("--camera: the eye and the center must differ");
            options.camera = std::make_pair(eye, center);
        }
        else if (argument == "--data-path")
            options.dataPaths.push_back(value());
        else if (!argument.empty() && argument[0] == '-')
            throw UsageError("unknown option '" + argument + "'");
        else if (!options.file.empty())
            throw UsageError("one file at a time: got '" + options.file + "' and '" + argument +
                             "'");
        else
            options.file = argument;
    }
    if (options.screenshot && options.file.empty())
        throw UsageError("--screenshot needs a robot, object or scene file to load");
    return options;
}

std::string viewerUsage()
{
    return "usage: simox-viewer [FILE] [options]\n"
           "Shows a Simox robot, object or scene (OpenSceneGraph in a Qt window).\n"
           "  --screenshot OUT.png  load FILE, render one frame to OUT.png and quit (no display "
           "needed)\n"
           "  --width W --height H  the picture's size for --screenshot (default 800 x 600)\n"
           "  --set NODE=VALUE      set a joint before showing (radians, mm); repeatable\n"
           "  --camera EX EY EZ CX CY CZ  look from eye at center (mm, z up) instead of framing "
           "everything\n"
           "  --mode MODE           full (default), collision or colldata\n"
           "  --frames              draw a coordinate frame at every robot node\n"
           "  --grasps              draw the TCP frames of all grasp sets of the objects\n"
           "  --hand                as --grasps, and the end effector at each grasp\n"
           "  --data-path DIR       another folder to resolve file names against; repeatable\n"
           "  -h, --help            this text\n";
}

} // namespace simox::viewer
