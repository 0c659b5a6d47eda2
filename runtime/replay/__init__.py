"""A flight replayed in 3D in a browser: one self-contained HTML file from a results CSV and its frame, with
three.js bundled in (static/three.min.js, built once by js/build.sh and committed)."""
