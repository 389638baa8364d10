#include "acceleration_structure.h"

#include "errors.h"
#include "gpu_barriers.h"
#include "gpu_types.h"
#include "vk_check.h"
#include "vulkan_context.h"

namespace illum {
namespace {

// VK_KHR_acceleration_structure's entry points, found through the device.
struct StructureFunctions {
    PFN_vkGetAccelerationStructureBuildSizesKHR buildSizes;
    PFN_vkCreateAccelerationStructureKHR create;
    PFN_vkCmdBuildAccelerationStructuresKHR build;
    PFN_vkGetAccelerationStructureDeviceAddressKHR address;
};

StructureFunctions structureFunctions(VkDevice device) {
    StructureFunctions f{
        reinterpret_cast<PFN_vkGetAccelerationStructureBuildSizesKHR>(
            vkGetDeviceProcAddr(device, "vkGetAccelerationStructureBuildSizesKHR")),
        reinterpret_cast<PFN_vkCreateAccelerationStructureKHR>(
            vkGetDeviceProcAddr(device, "vkCreateAccelerationStructureKHR")),
        reinterpret_cast<PFN_vkCmdBuildAccelerationStructuresKHR>(
            vkGetDeviceProcAddr(device, "vkCmdBuildAccelerationStructuresKHR")),
        reinterpret_cast<PFN_vkGetAccelerationStructureDeviceAddressKHR>(
            vkGetDeviceProcAddr(device, "vkGetAccelerationStructureDeviceAddressKHR"))};
    if (!f.buildSizes || !f.create || !f.build || !f.address)
        throw Error("the device lacks VK_KHR_acceleration_structure's functions");
    return f;
}

VkDeviceSize scratchAlignment(const VulkanContext& context) {
    VkPhysicalDeviceAccelerationStructurePropertiesKHR structures{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_ACCELERATION_STRUCTURE_PROPERTIES_KHR};
    VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &structures};
    vkGetPhysicalDeviceProperties2(context.physicalDevice, &properties);
    return std::max<VkDeviceSize>(structures.minAccelerationStructureScratchOffsetAlignment, 1);
}

// One level: its storage and handle, made for `geometry`, and a scratch
// buffer for its build (kept by the caller until the build has run).
struct Level {
    Buffer storage;
    OwnedAccelerationStructure handle;
    Buffer scratch;
    VkDeviceAddress scratchAddress = 0;
};

Level makeLevel(const VulkanContext& context, const StructureFunctions& f, VkAccelerationStructureTypeKHR type,
                VkAccelerationStructureBuildGeometryInfoKHR& build, uint32_t primitives) {
    VkAccelerationStructureBuildSizesInfoKHR sizes{VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_BUILD_SIZES_INFO_KHR};
    f.buildSizes(context.device, VK_ACCELERATION_STRUCTURE_BUILD_TYPE_DEVICE_KHR, &build, &primitives, &sizes);
    Level level;
    level.storage = Buffer(context, sizes.accelerationStructureSize,
                           VK_BUFFER_USAGE_ACCELERATION_STRUCTURE_STORAGE_BIT_KHR | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT,
                           MemoryUse::DeviceLocal);
    VkAccelerationStructureCreateInfoKHR info{VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_CREATE_INFO_KHR};
    info.buffer = level.storage.handle();
    info.size = sizes.accelerationStructureSize;
    info.type = type;
    VkAccelerationStructureKHR handle;
    VK_CHECK_CREATE(f.create(context.device, &info, nullptr, &handle));
    level.handle = OwnedAccelerationStructure(context.device, handle);
    const VkDeviceSize alignment = scratchAlignment(context);
    level.scratch = Buffer(context, sizes.buildScratchSize + alignment,
                           VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT,
                           MemoryUse::DeviceLocal);
    level.scratchAddress = (level.scratch.address() + alignment - 1) / alignment * alignment;
    build.dstAccelerationStructure = level.handle;
    build.scratchData.deviceAddress = level.scratchAddress;
    return level;
}

}  // namespace

SceneAccelerationStructure::SceneAccelerationStructure(const VulkanContext& context, const Buffer& vertices,
                                                       uint32_t vertexCount, const Buffer& indices,
                                                       uint32_t triangleCount, bool opaque) {
    const StructureFunctions f = structureFunctions(context.device);

    VkAccelerationStructureGeometryKHR triangles{VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_GEOMETRY_KHR};
    triangles.geometryType = VK_GEOMETRY_TYPE_TRIANGLES_KHR;
    triangles.flags = opaque ? VK_GEOMETRY_OPAQUE_BIT_KHR : 0;
    VkAccelerationStructureGeometryTrianglesDataKHR& data = triangles.geometry.triangles;
    data.sType = VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_GEOMETRY_TRIANGLES_DATA_KHR;
    data.vertexFormat = VK_FORMAT_R32G32B32_SFLOAT;
    data.vertexData.deviceAddress = vertices.address() + offsetof(gpu::Vertex, position);
    data.vertexStride = sizeof(gpu::Vertex);
    data.maxVertex = vertexCount > 0 ? vertexCount - 1 : 0;
    data.indexType = VK_INDEX_TYPE_UINT32;
    data.indexData.deviceAddress = indices.address();
    VkAccelerationStructureBuildGeometryInfoKHR bottomBuild{
        VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_BUILD_GEOMETRY_INFO_KHR};
    bottomBuild.type = VK_ACCELERATION_STRUCTURE_TYPE_BOTTOM_LEVEL_KHR;
    bottomBuild.flags = VK_BUILD_ACCELERATION_STRUCTURE_PREFER_FAST_TRACE_BIT_KHR;
    bottomBuild.mode = VK_BUILD_ACCELERATION_STRUCTURE_MODE_BUILD_KHR;
    bottomBuild.geometryCount = 1;
    bottomBuild.pGeometries = &triangles;
    Level bottom = makeLevel(context, f, VK_ACCELERATION_STRUCTURE_TYPE_BOTTOM_LEVEL_KHR, bottomBuild, triangleCount);

    // One instance of it, untransformed (the vertices are in world space).
    VkAccelerationStructureDeviceAddressInfoKHR bottomAddress{
        VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_DEVICE_ADDRESS_INFO_KHR};
    bottomAddress.accelerationStructure = bottom.handle;
    VkAccelerationStructureInstanceKHR instance{};
    instance.transform.matrix[0][0] = instance.transform.matrix[1][1] = instance.transform.matrix[2][2] = 1.0f;
    instance.mask = 0xff;
    instance.flags = VK_GEOMETRY_INSTANCE_TRIANGLE_FACING_CULL_DISABLE_BIT_KHR;  // a shadow has no back face
    instance.accelerationStructureReference = f.address(context.device, &bottomAddress);
    instances_ = uploadBuffer(context, &instance, sizeof(instance), kAccelerationStructureInput);

    VkAccelerationStructureGeometryKHR instances{VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_GEOMETRY_KHR};
    instances.geometryType = VK_GEOMETRY_TYPE_INSTANCES_KHR;
    instances.geometry.instances.sType = VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_GEOMETRY_INSTANCES_DATA_KHR;
    instances.geometry.instances.data.deviceAddress = instances_.address();
    VkAccelerationStructureBuildGeometryInfoKHR topBuild{VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_BUILD_GEOMETRY_INFO_KHR};
    topBuild.type = VK_ACCELERATION_STRUCTURE_TYPE_TOP_LEVEL_KHR;
    topBuild.flags = VK_BUILD_ACCELERATION_STRUCTURE_PREFER_FAST_TRACE_BIT_KHR;
    topBuild.mode = VK_BUILD_ACCELERATION_STRUCTURE_MODE_BUILD_KHR;
    topBuild.geometryCount = 1;
    topBuild.pGeometries = &instances;
    Level top = makeLevel(context, f, VK_ACCELERATION_STRUCTURE_TYPE_TOP_LEVEL_KHR, topBuild, 1);

    context.submitAndWait([&](VkCommandBuffer cmd) {
        // The uploads (vertices, indices, the instance) before the builds read them.
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                      VK_PIPELINE_STAGE_2_ACCELERATION_STRUCTURE_BUILD_BIT_KHR, VK_ACCESS_2_SHADER_READ_BIT);
        VkAccelerationStructureBuildRangeInfoKHR bottomRange{triangleCount, 0, 0, 0};
        const VkAccelerationStructureBuildRangeInfoKHR* bottomRanges = &bottomRange;
        f.build(cmd, 1, &bottomBuild, &bottomRanges);
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ACCELERATION_STRUCTURE_BUILD_BIT_KHR,
                      VK_ACCESS_2_ACCELERATION_STRUCTURE_WRITE_BIT_KHR,
                      VK_PIPELINE_STAGE_2_ACCELERATION_STRUCTURE_BUILD_BIT_KHR,
                      VK_ACCESS_2_ACCELERATION_STRUCTURE_READ_BIT_KHR);
        VkAccelerationStructureBuildRangeInfoKHR topRange{1, 0, 0, 0};
        const VkAccelerationStructureBuildRangeInfoKHR* topRanges = &topRange;
        f.build(cmd, 1, &topBuild, &topRanges);
        // Before any shading pass traces it.
        memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ACCELERATION_STRUCTURE_BUILD_BIT_KHR,
                      VK_ACCESS_2_ACCELERATION_STRUCTURE_WRITE_BIT_KHR, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                      VK_ACCESS_2_ACCELERATION_STRUCTURE_READ_BIT_KHR);
    });
    bottomStorage_ = std::move(bottom.storage);
    bottom_ = std::move(bottom.handle);
    topStorage_ = std::move(top.storage);
    top_ = std::move(top.handle);
}

}  // namespace illum
