//! The page's renderer lives in JavaScript, not here: `www/js/camera.js` (orbit and planar cameras,
//! projection, the inverse projection for dragging, painter's depth order) and `www/js/draw.js`
//! (the arm's primitives: links along the DH path, revolute joints as cylinders on their axes,
//! prismatic joints as boxes, frame triads, the velocity ellipsoid, the IK target).
//!
//! Why JS: a 2D canvas is driven call by call (`moveTo`, `lineTo`, `fill`, ...), so a Rust
//! renderer through web-sys would cross the wasm boundary for every one of those calls anyway,
//! while the numbers it draws (the frames from `fkineAll`, `jacob0`) already come from the core in
//! a handful of calls per frame. Keeping projection and drawing in JS keeps every kinematic result
//! in the core and lets the page change without rebuilding the crate. The camera, projection and
//! depth-order properties are checked in the browser tests (`tests/browser/run.mjs`).
//!
//! This module stays as the place for a future Rust renderer (for example draw lists computed in
//! the core and handed to JS as one typed array).
