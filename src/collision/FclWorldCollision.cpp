#include "ompl_dirt/collision/FclWorldCollision.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/broadphase/default_broadphase_callbacks.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision_object.h>

#include <atomic>
#include <cstdint>
#include <vector>

namespace ompl_dirt
{
    namespace
    {
        // Obstacles and body are extruded to the same height so that the test is planar.
        constexpr double kExtrusion = 1.0;

        fcl::Transform3d planarTransform(double x, double y, double yaw)
        {
            fcl::Transform3d tf = fcl::Transform3d::Identity();
            tf.translation() << x, y, 0.0;
            tf.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
            return tf;
        }
    }  // namespace

    struct FclWorldCollision::Impl
    {
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> obstacles;
        fcl::DynamicAABBTreeCollisionManagerd manager;
        double bodyLength = 0, bodyWidth = 0;
        std::uint64_t id = 0;  ///< unique among all instances ever made, for the threads' body objects
    };

    FclWorldCollision::FclWorldCollision(const World &world, const Footprint &footprint)
      : impl_(std::make_unique<Impl>())
    {
        for (const OrientedBox &box : world.obstacles)
        {
            auto shape = std::make_shared<fcl::Boxd>(box.sizeX, box.sizeY, kExtrusion);
            impl_->obstacles.push_back(std::make_unique<fcl::CollisionObjectd>(
                shape, planarTransform(box.centre.x, box.centre.y, box.yaw)));
            impl_->obstacles.back()->computeAABB();
            impl_->manager.registerObject(impl_->obstacles.back().get());
        }
        impl_->manager.setup();
        impl_->bodyLength = footprint.length;
        impl_->bodyWidth = footprint.width;
        static std::atomic<std::uint64_t> instances{0};
        impl_->id = ++instances;
    }

    FclWorldCollision::~FclWorldCollision() = default;
    FclWorldCollision::FclWorldCollision(FclWorldCollision &&) noexcept = default;
    FclWorldCollision &FclWorldCollision::operator=(FclWorldCollision &&) noexcept = default;

    bool FclWorldCollision::bodyCollides(double x, double y, double theta) const
    {
        if (impl_->obstacles.empty())
            return false;
        // The body object is moved to each pose, and FCL writes into its geometry too (the local bounding box), so
        // each thread keeps its own object and shape (threads may share this checker). They are made again only
        // when the thread turns to another checker.
        struct ThreadBody
        {
            std::uint64_t owner = 0;
            std::unique_ptr<fcl::CollisionObjectd> object;
        };
        thread_local ThreadBody body;
        if (body.owner != impl_->id || !body.object)
        {
            body.object = std::make_unique<fcl::CollisionObjectd>(
                std::make_shared<fcl::Boxd>(impl_->bodyLength, impl_->bodyWidth, kExtrusion));
            body.owner = impl_->id;
        }
        body.object->setTransform(planarTransform(x, y, theta));
        body.object->computeAABB();
        fcl::DefaultCollisionData<double> data;
        impl_->manager.collide(body.object.get(), &data, fcl::DefaultCollisionFunction<double>);
        return data.result.isCollision();
    }
}  // namespace ompl_dirt
