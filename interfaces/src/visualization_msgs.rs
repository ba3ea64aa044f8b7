//! visualization_msgs: Marker and MarkerArray as in Jazzy/Kilted (with the texture, UV and mesh-file fields).

use crate::builtin_interfaces::Duration;
use crate::geometry_msgs::{Point, Pose, Vector3};
use crate::sensor_msgs::CompressedImage;
use crate::std_msgs::{ColorRGBA, Header};

ros_msg! {
    /// visualization_msgs/UVCoordinate.
    #[derive(Default, Copy)]
    pub struct UVCoordinate("visualization_msgs", "UVCoordinate") {
        /// u texture coordinate.
        pub u: f32,
        /// v texture coordinate.
        pub v: f32,
    }
}

ros_msg! {
    /// visualization_msgs/MeshFile.
    #[derive(Default)]
    pub struct MeshFile("visualization_msgs", "MeshFile") {
        /// The mesh file name (with its extension).
        pub filename: String,
        /// The file content.
        pub data: Vec<u8>,
    }
}

ros_msg! {
    /// visualization_msgs/Marker.
    #[derive(Default)]
    pub struct Marker("visualization_msgs", "Marker") {
        /// Stamp and frame.
        pub header: Header,
        /// Namespace (with `id`, identifies the marker).
        pub ns: String,
        /// Id within the namespace.
        pub id: i32,
        /// Shape: one of the `Marker::*` shape constants.
        pub r#type: i32,
        /// ADD/MODIFY, DELETE or DELETEALL.
        pub action: i32,
        /// Pose of the marker.
        pub pose: Pose,
        /// Size (m).
        pub scale: Vector3,
        /// Colour.
        pub color: ColorRGBA,
        /// How long it stays (0 = forever).
        pub lifetime: Duration,
        /// Re-transform every frame.
        pub frame_locked: bool,
        /// Points (line strips, lists, ...).
        pub points: Vec<Point>,
        /// Per-point colours.
        pub colors: Vec<ColorRGBA>,
        /// Texture resource URI.
        pub texture_resource: String,
        /// Texture image.
        pub texture: CompressedImage,
        /// Texture coordinates.
        pub uv_coordinates: Vec<UVCoordinate>,
        /// Text (TEXT_VIEW_FACING).
        pub text: String,
        /// Mesh resource URI (MESH_RESOURCE).
        pub mesh_resource: String,
        /// Embedded mesh file.
        pub mesh_file: MeshFile,
        /// Use the mesh's own materials.
        pub mesh_use_embedded_materials: bool,
    }
}

impl Marker {
    /// Shape: arrow.
    pub const ARROW: i32 = 0;
    /// Shape: cube.
    pub const CUBE: i32 = 1;
    /// Shape: sphere.
    pub const SPHERE: i32 = 2;
    /// Shape: cylinder.
    pub const CYLINDER: i32 = 3;
    /// Shape: line strip.
    pub const LINE_STRIP: i32 = 4;
    /// Shape: line list.
    pub const LINE_LIST: i32 = 5;
    /// Shape: cube list.
    pub const CUBE_LIST: i32 = 6;
    /// Shape: sphere list.
    pub const SPHERE_LIST: i32 = 7;
    /// Shape: points.
    pub const POINTS: i32 = 8;
    /// Shape: text.
    pub const TEXT_VIEW_FACING: i32 = 9;
    /// Shape: mesh.
    pub const MESH_RESOURCE: i32 = 10;
    /// Shape: triangle list.
    pub const TRIANGLE_LIST: i32 = 11;
    /// Action: add or modify.
    pub const ADD: i32 = 0;
    /// Action: add or modify.
    pub const MODIFY: i32 = 0;
    /// Action: delete this marker.
    pub const DELETE: i32 = 2;
    /// Action: delete all markers (of this namespace, in RViz).
    pub const DELETEALL: i32 = 3;
}

ros_msg! {
    /// visualization_msgs/MarkerArray.
    #[derive(Default)]
    pub struct MarkerArray("visualization_msgs", "MarkerArray") {
        /// The markers.
        pub markers: Vec<Marker>,
    }
}
