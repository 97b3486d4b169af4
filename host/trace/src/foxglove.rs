//! Foxglove's well-known schemas as JSON schemas — `foxglove.SceneUpdate`,
//! `foxglove.Log`, `foxglove.FrameTransforms` — with the field names and
//! types of Foxglove's published schemas, so that Foxglove's 3D and Log
//! panels read the JSON-encoded messages.

use serde_json::{Value, json};

fn number(description: &str) -> Value {
    json!({ "type": "number", "description": description })
}

fn integer(description: &str) -> Value {
    json!({ "type": "integer", "description": description })
}

fn string(description: &str) -> Value {
    json!({ "type": "string", "description": description })
}

fn boolean(description: &str) -> Value {
    json!({ "type": "boolean", "description": description })
}

fn array(items: Value, description: &str) -> Value {
    json!({ "type": "array", "items": items, "description": description })
}

fn object(title: &str, description: &str, properties: Value) -> Value {
    json!({ "title": title, "description": description, "type": "object", "properties": properties })
}

/// A choice of integer constants, by name.
fn constants(title: &str, description: &str, names: &[&str]) -> Value {
    let options: Vec<Value> = names
        .iter()
        .enumerate()
        .map(|(i, name)| json!({ "title": name, "const": i }))
        .collect();
    json!({ "title": title, "description": description, "oneOf": options })
}

/// A time stamp or a duration: seconds and nanoseconds.
fn time(title: &str, description: &str) -> Value {
    json!({
        "type": "object",
        "title": title,
        "description": description,
        "properties": {
            "sec": { "type": "integer" },
            "nsec": { "type": "integer", "minimum": 0, "maximum": 999_999_999 }
        }
    })
}

fn xyz(title: &str, description: &str) -> Value {
    object(
        title,
        description,
        json!({ "x": number("x"), "y": number("y"), "z": number("z") }),
    )
}

fn quaternion(description: &str) -> Value {
    object(
        "foxglove.Quaternion",
        description,
        json!({ "x": number("x"), "y": number("y"), "z": number("z"), "w": number("w") }),
    )
}

fn pose(description: &str) -> Value {
    object(
        "foxglove.Pose",
        description,
        json!({
            "position": xyz("foxglove.Vector3", "Position"),
            "orientation": quaternion("Orientation"),
        }),
    )
}

fn color(description: &str) -> Value {
    object(
        "foxglove.Color",
        description,
        json!({
            "r": number("Red, 0 to 1"),
            "g": number("Green, 0 to 1"),
            "b": number("Blue, 0 to 1"),
            "a": number("Alpha, 0 to 1"),
        }),
    )
}

fn points(description: &str) -> Value {
    array(xyz("foxglove.Point3", "A point"), description)
}

fn indices() -> Value {
    array(
        json!({ "type": "integer", "minimum": 0 }),
        "Indices into points and colors",
    )
}

/// A shape of a pose, a size and a colour (cube, sphere).
fn solid(title: &str, description: &str) -> Value {
    object(
        title,
        description,
        json!({
            "pose": pose("Centre and orientation"),
            "size": xyz("foxglove.Vector3", "Size along each axis"),
            "color": color("Colour"),
        }),
    )
}

fn scene_entity() -> Value {
    object(
        "foxglove.SceneEntity",
        "A visual element in a 3D scene",
        json!({
            "timestamp": time("time", "Time stamp of the entity"),
            "frame_id": string("Frame of reference"),
            "id": string("Identifier, unique per topic"),
            "lifetime": time("duration", "How long it stays; zero: until replaced or deleted"),
            "frame_locked": boolean("Whether it follows its frame as the frame moves"),
            "metadata": array(
                object(
                    "foxglove.KeyValuePair",
                    "A key with its value",
                    json!({ "key": string("Key"), "value": string("Value") }),
                ),
                "Metadata",
            ),
            "arrows": array(
                object(
                    "foxglove.ArrowPrimitive",
                    "An arrow",
                    json!({
                        "pose": pose("Tail and direction"),
                        "shaft_length": number("Shaft length"),
                        "shaft_diameter": number("Shaft diameter"),
                        "head_length": number("Head length"),
                        "head_diameter": number("Head diameter"),
                        "color": color("Colour"),
                    }),
                ),
                "Arrow primitives",
            ),
            "cubes": array(solid("foxglove.CubePrimitive", "A cube or box"), "Cube primitives"),
            "spheres": array(
                solid("foxglove.SpherePrimitive", "A sphere or ellipsoid"),
                "Sphere primitives",
            ),
            "cylinders": array(
                object(
                    "foxglove.CylinderPrimitive",
                    "A cylinder or truncated cone",
                    json!({
                        "pose": pose("Centre and orientation"),
                        "size": xyz("foxglove.Vector3", "Size of its bounding box"),
                        "bottom_scale": number("Bottom diameter ratio, 0 to 1"),
                        "top_scale": number("Top diameter ratio, 0 to 1"),
                        "color": color("Colour"),
                    }),
                ),
                "Cylinder primitives",
            ),
            "lines": array(
                object(
                    "foxglove.LinePrimitive",
                    "Points connected by lines",
                    json!({
                        "type": constants(
                            "foxglove.LineType",
                            "How the points are connected",
                            &["LINE_STRIP", "LINE_LOOP", "LINE_LIST"],
                        ),
                        "pose": pose("Origin of the points"),
                        "thickness": number("Line thickness"),
                        "scale_invariant": boolean("Whether thickness is in screen pixels"),
                        "points": points("Points along the line"),
                        "color": color("Colour of the whole line"),
                        "colors": array(color("A colour"), "Colour per point"),
                        "indices": indices(),
                    }),
                ),
                "Line primitives",
            ),
            "triangles": array(
                object(
                    "foxglove.TriangleListPrimitive",
                    "A set of triangles",
                    json!({
                        "pose": pose("Origin of the triangles"),
                        "points": points("Vertices, three per triangle"),
                        "color": color("Colour of the whole shape"),
                        "colors": array(color("A colour"), "Colour per vertex"),
                        "indices": indices(),
                    }),
                ),
                "Triangle list primitives",
            ),
            "texts": array(
                object(
                    "foxglove.TextPrimitive",
                    "A text label",
                    json!({
                        "pose": pose("Centre of the text box"),
                        "billboard": boolean("Whether the text faces the camera"),
                        "font_size": number("Font size"),
                        "scale_invariant": boolean("Whether font_size is in screen pixels"),
                        "color": color("Colour"),
                        "text": string("Text"),
                    }),
                ),
                "Text primitives",
            ),
            "models": array(
                object(
                    "foxglove.ModelPrimitive",
                    "A 3D model",
                    json!({
                        "pose": pose("Origin of the model"),
                        "scale": xyz("foxglove.Vector3", "Scale along each axis"),
                        "color": color("Colour if override_color"),
                        "override_color": boolean("Whether color replaces the model's materials"),
                        "url": string("Model URL"),
                        "media_type": string("Media type of data"),
                        "data": { "type": "string", "contentEncoding": "base64", "description": "Embedded model" },
                    }),
                ),
                "Model primitives",
            ),
        }),
    )
}

/// `foxglove.SceneUpdate`: entities to add or replace, and deletions.
pub fn scene_update() -> Value {
    let mut schema = object(
        "foxglove.SceneUpdate",
        "An update to the entities displayed in a 3D scene",
        json!({
            "deletions": array(
                object(
                    "foxglove.SceneEntityDeletion",
                    "Entities to remove",
                    json!({
                        "timestamp": time("time", "Only matching entities earlier than this are deleted"),
                        "type": constants(
                            "foxglove.SceneEntityDeletionType",
                            "Which entities",
                            &["MATCHING_ID", "ALL"],
                        ),
                        "id": string("The entity's id, for MATCHING_ID"),
                    }),
                ),
                "Scene entities to delete",
            ),
            "entities": array(scene_entity(), "Scene entities to add or replace"),
        }),
    );
    schema["$comment"] =
        json!("adaptask: the field names and types of Foxglove's foxglove.SceneUpdate");
    schema
}

/// `foxglove.Log`: one log line.
pub fn log() -> Value {
    object(
        "foxglove.Log",
        "A log message",
        json!({
            "timestamp": time("time", "Time stamp of the line"),
            "level": constants(
                "foxglove.LogLevel",
                "Log level",
                &["UNKNOWN", "DEBUG", "INFO", "WARNING", "ERROR", "FATAL"],
            ),
            "message": string("Log message"),
            "name": string("Process or node name"),
            "file": string("File name"),
            "line": integer("Line number in the file"),
        }),
    )
}

/// `foxglove.FrameTransforms`: transforms between frames.
pub fn frame_transforms() -> Value {
    object(
        "foxglove.FrameTransforms",
        "An array of FrameTransform messages",
        json!({
            "transforms": array(
                object(
                    "foxglove.FrameTransform",
                    "A transform between two frames",
                    json!({
                        "timestamp": time("time", "Time stamp of the transform"),
                        "parent_frame_id": string("Parent frame"),
                        "child_frame_id": string("Child frame"),
                        "translation": xyz("foxglove.Vector3", "Translation"),
                        "rotation": quaternion("Rotation"),
                    }),
                ),
                "Array of transforms",
            ),
        }),
    )
}
