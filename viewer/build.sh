#!/bin/sh
# Rebuild clothwild/assets/viewer/viewer.js from viewer/main.js and three.js (npm).
# Needs node and npm; the output is committed, so users never need them.
set -e
cd "$(dirname "$0")"
npm install --no-audit --no-fund --silent
mkdir -p ../clothwild/assets/viewer
npx esbuild main.js --bundle --minify --format=iife --target=es2020 \
    --legal-comments=none --outfile=../clothwild/assets/viewer/viewer.js
cp node_modules/three/LICENSE ../clothwild/assets/viewer/THREE_LICENSE
echo "built ../clothwild/assets/viewer/viewer.js"
