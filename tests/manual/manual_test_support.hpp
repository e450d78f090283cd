#pragma once
// Helpers for the manual's API test (tests/manual): files, the hand-computed expectations of
// tests/data/demo_expected.json, and pose comparisons. Nothing here calls the library's kinematics.

#include "shared_data.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace manual_test
{

namespace fs = std::filesystem;
using json = nlohmann::json;

constexpr float kPi = 3.14159265358979f;
inline float deg(float d)
{
    return d * kPi / 180.0f;
}

inline std::string demoArmFile()
{
    return (simox::test::projectDataDir() / "robots/demo_arm/demo_arm.xml").string();
}
inline std::string projectData(const std::string& relative)
{
    return (simox::test::projectDataDir() / relative).string();
}
inline std::string manualFixture(const std::string& name)
{
    return (simox::test::testDataDir() / "manual" / name).string();
}
inline std::string sharedSimox(const std::string& relative)
{
    return simox::test::sharedPath("data/simox/" + relative).string();
}

/// tests/data/demo_expected.json (hand-computed, see tests/data).
inline const json& demoExpected()
{
    static const json j = []
    {
        std::ifstream in(simox::test::testDataDir() / "demo_expected.json");
        return json::parse(in);
    }();
    return j;
}

/// The entry `name` of demo_expected.json's "poses" for `file` (relative to the project).
inline const json& expectedPose(const std::string& file, const std::string& name)
{
    for (const json& e : demoExpected().at("poses").at(file))
    {
        if (e.at("name") == name)
        {
            return e;
        }
    }
    throw std::runtime_error("no expected pose " + name + " for " + file);
}

inline std::map<std::string, float> configOf(const json& entry)
{
    std::map<std::string, float> c;
    for (const auto& [k, v] : entry.at("config").items())
    {
        c[k] = v.get<float>();
    }
    return c;
}

inline Eigen::Vector3f vec3(const json& a)
{
    return Eigen::Vector3f(a.at(0).get<float>(), a.at(1).get<float>(), a.at(2).get<float>());
}

inline Eigen::Matrix3f mat3(const json& rows)
{
    Eigen::Matrix3f m;
    for (int r = 0; r < 3; ++r)
    {
        for (int c = 0; c < 3; ++c)
        {
            m(r, c) = rows.at(r).at(c).get<float>();
        }
    }
    return m;
}

inline Eigen::Matrix4f pose(const Eigen::Matrix3f& r, const Eigen::Vector3f& p)
{
    Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
    m.block<3, 3>(0, 0) = r;
    m.block<3, 1>(0, 3) = p;
    return m;
}
inline Eigen::Matrix4f translation(float x, float y, float z)
{
    return pose(Eigen::Matrix3f::Identity(), Eigen::Vector3f(x, y, z));
}

inline ::testing::AssertionResult positionNear(const Eigen::Matrix4f& m, const Eigen::Vector3f& p,
                                               float tol = 1e-2f)
{
    const Eigen::Vector3f got = m.block<3, 1>(0, 3);
    if ((got - p).cwiseAbs().maxCoeff() <= tol)
    {
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure()
           << "position (" << got.transpose() << ") expected (" << p.transpose() << ")";
}
inline ::testing::AssertionResult vectorNear(const Eigen::Vector3f& got, const Eigen::Vector3f& p,
                                             float tol = 1e-2f)
{
    if ((got - p).cwiseAbs().maxCoeff() <= tol)
    {
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure()
           << "(" << got.transpose() << ") expected (" << p.transpose() << ")";
}
inline ::testing::AssertionResult rotationNear(const Eigen::Matrix4f& m, const Eigen::Matrix3f& r,
                                               float tol = 1e-4f)
{
    const Eigen::Matrix3f got = m.block<3, 3>(0, 0);
    if ((got - r).cwiseAbs().maxCoeff() <= tol)
    {
        return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure() << "rotation\n" << got << "\nexpected\n" << r;
}
inline ::testing::AssertionResult poseNear(const Eigen::Matrix4f& m, const Eigen::Matrix4f& e,
                                           float tolPos = 1e-2f, float tolRot = 1e-4f)
{
    auto p = positionNear(m, e.block<3, 1>(0, 3), tolPos);
    if (!p)
    {
        return p;
    }
    return rotationNear(m, e.block<3, 3>(0, 0), tolRot);
}

/// Axis-aligned extents of a vertex list, computed here (not by the library).
struct Extents
{
    Eigen::Vector3f min = Eigen::Vector3f::Constant(1e30f);
    Eigen::Vector3f max = Eigen::Vector3f::Constant(-1e30f);
};
template <typename Mesh> Extents extentsOf(const Mesh& mesh)
{
    Extents e;
    for (const Eigen::Vector3f& v : mesh.vertices)
    {
        e.min = e.min.cwiseMin(v);
        e.max = e.max.cwiseMax(v);
    }
    return e;
}

/// A folder below the system temp dir, removed at the end of the test.
struct TempDir
{
    fs::path path;
    TempDir()
    {
        path = fs::temp_directory_path() /
               ("simox_manual_" + std::to_string(::getpid()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(path);
    }
    ~TempDir() { fs::remove_all(path); }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    std::string write(const std::string& name, const std::string& text) const
    {
        std::ofstream(path / name) << text;
        return (path / name).string();
    }
};

} // namespace manual_test
