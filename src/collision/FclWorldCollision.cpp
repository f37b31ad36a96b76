#include "ompl_dirt/collision/FclWorldCollision.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/broadphase/default_broadphase_callbacks.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision_object.h>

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
        std::shared_ptr<fcl::CollisionGeometryd> bodyShape;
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
        impl_->bodyShape = std::make_shared<fcl::Boxd>(footprint.length, footprint.width, kExtrusion);
    }

    FclWorldCollision::~FclWorldCollision() = default;
    FclWorldCollision::FclWorldCollision(FclWorldCollision &&) noexcept = default;
    FclWorldCollision &FclWorldCollision::operator=(FclWorldCollision &&) noexcept = default;

    bool FclWorldCollision::bodyCollides(double x, double y, double theta) const
    {
        if (impl_->obstacles.empty())
            return false;
        // A body object per call (its constructor computes the AABB), so that threads can share this object.
        fcl::CollisionObjectd body(impl_->bodyShape, planarTransform(x, y, theta));
        fcl::DefaultCollisionData<double> data;
        impl_->manager.collide(&body, &data, fcl::DefaultCollisionFunction<double>);
        return data.result.isCollision();
    }
}  // namespace ompl_dirt
