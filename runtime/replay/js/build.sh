#!/bin/sh
# Rebuild ../static/three.min.js from the npm registry's three.js (versions pinned in package.json and
# package-lock.json). Needed only when entry.js or the versions change: the bundle is committed.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$here/package.json" "$here/entry.js" "$work/"
[ -f "$here/package-lock.json" ] && cp "$here/package-lock.json" "$work/"
cd "$work"
if [ -f package-lock.json ]; then npm ci --silent; else npm install --silent; cp package-lock.json "$here/"; fi
npx esbuild entry.js --bundle --minify --format=iife --global-name=THREE --legal-comments=inline \
  --target=es2020 --outfile="$here/../static/three.min.js"
version=$(node -p "JSON.parse(require('fs').readFileSync('node_modules/three/package.json')).version")
{ printf '/*! three.js %s (npm), bundled by esbuild from runtime/replay/js/entry.js; MIT licence: three.LICENSE */\n' \
    "$version"; cat "$here/../static/three.min.js"; } > bundle.js && mv bundle.js "$here/../static/three.min.js"
cp node_modules/three/LICENSE "$here/../static/three.LICENSE"
echo "three $version -> ../static/three.min.js"
