// The 3D view of the HTML report: a hand-written renderer on a 2D canvas
// (no WebGL, so it also runs where there is no GPU): orthographic
// projection, faces sorted back to front, flat shading, rotate, move and
// zoom with the mouse, element name and quality under the pointer. It marks
// the page's body with data-render="ok" (or "error: ...") once drawn, so
// that a headless browser can tell that it ran.
#include "html_report.hpp"

namespace dmo::cli {

const char* viewer_script() {
    return R"JS((function () {
'use strict';
var body = document.body;
function fail(error) {
  var message = error && error.message ? error.message : String(error);
  body.setAttribute('data-render', 'error: ' + message);
  var status = document.getElementById('render-status');
  if (status) status.textContent = 'The 3D view failed: ' + message;
}
window.addEventListener('error', function (event) { fail(event.error || event.message); });

// Faces of each element type (by the ElementType value), as local node lists (Gmsh node order).
var FACES = {
  2: [[0, 1, 2]],
  3: [[0, 1, 2, 3]],
  4: [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
  5: [[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7]],
  6: [[0, 2, 1], [3, 4, 5], [0, 1, 4, 3], [1, 2, 5, 4], [2, 0, 3, 5]],
  7: [[0, 3, 2, 1], [0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]]
};
var NODES = {2: 3, 3: 4, 4: 4, 5: 8, 6: 6, 7: 5};

function histogramToggle() {
  var box = document.getElementById('linear-histogram');
  if (!box) return;
  box.addEventListener('change', function () {
    document.getElementById('histogram').setAttribute('display', box.checked ? 'none' : 'inline');
    document.getElementById('histogram-linear').setAttribute('display', box.checked ? 'inline' : 'none');
  });
}

function parseColour(hex) {
  return [parseInt(hex.substr(1, 2), 16), parseInt(hex.substr(3, 2), 16), parseInt(hex.substr(5, 2), 16)];
}

function main() {
  histogramToggle();
  var data = JSON.parse(document.getElementById('dmo-data').textContent);
  var count = data.types.length;
  var first = new Int32Array(count + 1);
  for (var e = 0; e < count; ++e) {
    var k = NODES[data.types[e]];
    if (!k) throw new Error('element ' + e + ' has an unknown kind ' + data.types[e]);
    first[e + 1] = first[e] + k;
  }
  if (first[count] !== data.nodes.length) throw new Error('the elements\' nodes do not match their kinds');
  var vertexCount = data.points.length / 3;
  for (var n = 0; n < data.nodes.length; ++n)
    if (data.nodes[n] < 0 || data.nodes[n] >= vertexCount) throw new Error('node ' + n + ' is out of range');

  // Every face of every element; a face drawn for a volume mesh is on the outside of the rings shown
  // (used once among them), or belongs to a worst element.
  var faces = [];
  for (e = 0; e < count; ++e) {
    var local = FACES[data.types[e]];
    for (var f = 0; f < local.length; ++f) {
      var v = local[f].map(function (j) { return data.nodes[first[e] + j]; });
      faces.push({element: e, v: v, key: v.slice().sort(function (a, b) { return a - b; }).join(' ')});
    }
  }

  var stops = data.stops.map(function (s) { return [s[0], parseColour(s[1])]; });
  var invertedColour = parseColour(data.inverted_colour);
  function colour(q) {
    if (q === null || !(q > 0)) return invertedColour;
    q = Math.min(q, 1);
    var i = 1;
    while (i + 1 < stops.length && q > stops[i][0]) ++i;
    var t = (q - stops[i - 1][0]) / (stops[i][0] - stops[i - 1][0]), a = stops[i - 1][1], b = stops[i][1];
    return [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])];
  }

  var canvas = document.getElementById('dmo-canvas');
  var context = canvas.getContext('2d');
  if (!context) throw new Error('no 2D canvas');
  var tooltip = document.getElementById('dmo-tooltip');
  var ringsInput = document.getElementById('rings'), opacityInput = document.getElementById('opacity');
  var centreInput = document.getElementById('centre'), before = document.getElementById('show-before');
  ringsInput.value = String(data.rings);
  opacityInput.value = data.volume ? '0.3' : '1';
  for (e = 0; e < data.seeds; ++e) {
    var option = document.createElement('option');
    option.value = String(e);
    option.textContent = 'worst ' + (e + 1) + ': ' + name(e);
    centreInput.appendChild(option);
  }

  function name(e) {
    var label = data.kinds[data.types[e]] + ' ' + data.ids[e];
    return data.tags[e] === null ? label : label + ' (tag ' + data.tags[e] + ')';
  }
  function positions() { return before && before.checked ? data.points_before : data.points; }
  function qualities() { return before && before.checked ? data.q_before : data.q; }

  // The view: a rotation (rows: screen x, y and the direction towards the viewer), zoom and shift.
  var rotation, zoom, shift, fit = null;
  function initialRotation() {
    if (data.planar) {
      var n = data.normal, len = Math.hypot(n[0], n[1], n[2]) || 1;
      var z = [n[0] / len, n[1] / len, n[2] / len];
      var helper = Math.abs(z[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
      var y = normalise(cross(z, helper)), x = cross(y, z);
      return [x, y, z];
    }
    return multiply(rotationX(-0.45), rotationY(0.6));
  }
  function reset() { rotation = initialRotation(); zoom = 1; shift = [0, 0]; fit = null; }
  function cross(a, b) { return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]; }
  function normalise(a) { var l = Math.hypot(a[0], a[1], a[2]) || 1; return [a[0] / l, a[1] / l, a[2] / l]; }
  function rotationX(t) { var c = Math.cos(t), s = Math.sin(t); return [[1, 0, 0], [0, c, -s], [0, s, c]]; }
  function rotationY(t) { var c = Math.cos(t), s = Math.sin(t); return [[c, 0, s], [0, 1, 0], [-s, 0, c]]; }
  function multiply(a, b) {
    var out = [[0, 0, 0], [0, 0, 0], [0, 0, 0]];
    for (var i = 0; i < 3; ++i)
      for (var j = 0; j < 3; ++j) out[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
    return out;
  }

  function centreOf(p) {
    var which = Number(centreInput.value);
    if (which < 0) return [0, 0, 0];
    var c = [0, 0, 0], k = first[which + 1] - first[which];
    for (var j = first[which]; j < first[which + 1]; ++j)
      for (var a = 0; a < 3; ++a) c[a] += p[3 * data.nodes[j] + a] / k;
    return c;
  }

  var drawn = [], screen = null;
  function visibleFaces(rings) {
    var used = new Map(), out = [];
    faces.forEach(function (face) {
      if (data.ring[face.element] <= rings) used.set(face.key, (used.get(face.key) || 0) + 1);
    });
    faces.forEach(function (face) {
      var ring = data.ring[face.element];
      if (ring > rings) return;
      if (!data.volume || ring === 0 || used.get(face.key) === 1) out.push(face);
    });
    return out;
  }

  function render() {
    var ratio = window.devicePixelRatio || 1;
    var width = canvas.clientWidth || 900, height = canvas.clientHeight || 560;
    if (canvas.width !== Math.round(width * ratio) || canvas.height !== Math.round(height * ratio)) {
      canvas.width = Math.round(width * ratio);
      canvas.height = Math.round(height * ratio);
    }
    context.setTransform(ratio, 0, 0, ratio, 0, 0);
    context.clearRect(0, 0, width, height);
    var rings = Number(ringsInput.value), opacity = Number(opacityInput.value);
    document.getElementById('rings-value').textContent = String(rings);
    var p = positions(), q = qualities(), c = centreOf(p);
    var list = visibleFaces(rings);
    screen = new Float64Array(p.length);
    for (var i = 0; i < vertexCount; ++i) {
      var x = p[3 * i] - c[0], y = p[3 * i + 1] - c[1], z = p[3 * i + 2] - c[2];
      for (var a = 0; a < 3; ++a) screen[3 * i + a] = rotation[a][0] * x + rotation[a][1] * y + rotation[a][2] * z;
    }
    // Fit what is shown into the canvas when the view is reset or shows other elements (not while it turns).
    var fitKey = rings + ' ' + centreInput.value + ' ' + width + ' ' + height;
    if (fit === null || fit.key !== fitKey) {
      var extent = [0, 0];
      list.forEach(function (face) {
        face.v.forEach(function (j) {
          extent[0] = Math.max(extent[0], Math.abs(screen[3 * j]));
          extent[1] = Math.max(extent[1], Math.abs(screen[3 * j + 1]));
        });
      });
      fit = {key: fitKey, scale: 0.46 * Math.min(width / (extent[0] || 1), height / (extent[1] || 1))};
    }
    var scale = fit.scale * zoom;
    list.forEach(function (face) {
      var depth = 0;
      face.v.forEach(function (j) { depth += screen[3 * j + 2]; });
      face.depth = depth / face.v.length;
    });
    list.sort(function (f, g) { return f.depth - g.depth; });
    var sx = function (j) { return width / 2 + shift[0] + scale * screen[3 * j]; };
    var sy = function (j) { return height / 2 + shift[1] - scale * screen[3 * j + 1]; };
    drawn = [];
    context.lineJoin = 'round';
    list.forEach(function (face) {
      var v = face.v, a = 3 * v[0], b = 3 * v[1], d = 3 * v[2];
      var normal = normalise(cross([screen[b] - screen[a], screen[b + 1] - screen[a + 1], screen[b + 2] - screen[a + 2]],
                                   [screen[d] - screen[a], screen[d + 1] - screen[a + 1], screen[d + 2] - screen[a + 2]]));
      var shade = 0.6 + 0.4 * Math.abs(normal[2]);
      var rgb = colour(q[face.element]);
      var points = v.map(function (j) { return [sx(j), sy(j)]; });
      context.globalAlpha = data.ring[face.element] === 0 ? 1 : opacity;
      context.beginPath();
      context.moveTo(points[0][0], points[0][1]);
      for (var k = 1; k < points.length; ++k) context.lineTo(points[k][0], points[k][1]);
      context.closePath();
      context.fillStyle = 'rgb(' + Math.round(rgb[0] * shade) + ',' + Math.round(rgb[1] * shade) + ',' + Math.round(rgb[2] * shade) + ')';
      context.fill();
      context.strokeStyle = data.ring[face.element] === 0 ? 'rgba(0,0,0,0.9)' : 'rgba(0,0,0,0.22)';
      context.lineWidth = data.ring[face.element] === 0 ? 2 : 0.6;
      context.stroke();
      drawn.push({element: face.element, points: points});
    });
    context.globalAlpha = 1;
    body.setAttribute('data-faces', String(drawn.length));
  }

  function inside(points, x, y) {
    var hit = false;
    for (var i = 0, j = points.length - 1; i < points.length; j = i++) {
      var a = points[i], b = points[j];
      if ((a[1] > y) !== (b[1] > y) && x < (b[0] - a[0]) * (y - a[1]) / (b[1] - a[1]) + a[0]) hit = !hit;
    }
    return hit;
  }
  function pick(x, y) {
    for (var i = drawn.length - 1; i >= 0; --i)
      if (inside(drawn[i].points, x, y)) return drawn[i].element;
    return -1;
  }

  var drag = null;
  canvas.addEventListener('pointerdown', function (event) {
    drag = {x: event.clientX, y: event.clientY, move: event.shiftKey};
    canvas.setPointerCapture(event.pointerId);
    tooltip.style.display = 'none';
  });
  canvas.addEventListener('pointerup', function () { drag = null; });
  canvas.addEventListener('pointermove', function (event) {
    var box = canvas.getBoundingClientRect(), x = event.clientX - box.left, y = event.clientY - box.top;
    if (drag) {
      var dx = event.clientX - drag.x, dy = event.clientY - drag.y;
      drag.x = event.clientX;
      drag.y = event.clientY;
      if (drag.move) shift = [shift[0] + dx, shift[1] + dy];
      else rotation = multiply(multiply(rotationY(dx * 0.01), rotationX(dy * 0.01)), rotation);
      render();
      return;
    }
    var e = pick(x, y);
    if (e < 0) { tooltip.style.display = 'none'; return; }
    var q = data.q[e], text = name(e) + (data.ring[e] === 0 ? ' (one of the worst)' : ', ring ' + data.ring[e]) + ': quality ' +
        (q === null ? 'undefined' : q.toFixed(6));
    if (data.q_before) text += ' (before ' + (data.q_before[e] === null ? 'undefined' : data.q_before[e].toFixed(6)) + ')';
    tooltip.textContent = text;
    tooltip.style.left = (x + 14) + 'px';
    tooltip.style.top = (y + 10) + 'px';
    tooltip.style.display = 'block';
  });
  canvas.addEventListener('pointerleave', function () { tooltip.style.display = 'none'; });
  canvas.addEventListener('wheel', function (event) {
    event.preventDefault();
    zoom *= Math.exp(-event.deltaY * 0.0015);
    render();
  }, {passive: false});
  [ringsInput, opacityInput, centreInput, before, document.getElementById('show-after')].forEach(function (input) {
    if (input) input.addEventListener('input', render);
    if (input) input.addEventListener('change', render);
  });
  document.getElementById('reset-view').addEventListener('click', function () { reset(); render(); });
  window.addEventListener('resize', render);
  reset();
  render();
  body.setAttribute('data-render', 'ok');
}

try { main(); } catch (error) { fail(error); }
})();
)JS";
}

}  // namespace dmo::cli
