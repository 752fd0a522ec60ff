// W07P3 as the course has students write it, in WebGL2. A benchmark peer (bench/run.mjs).
'use strict';

var gl;
var g_tex_ready = 0;
var g_program;
var g_vertexCount = 0;
var g_part = 3;
var g_dirty = true;
var g_drawn = false;
var params = new URLSearchParams(location.search);

// --- the bits of MV.js that the exercise needs (column-major, as uniformMatrix4fv takes them) ---
function mult(a, b) {
    var r = new Float32Array(16);
    for (var c = 0; c < 4; ++c)
        for (var row = 0; row < 4; ++row) {
            var s = 0;
            for (var k = 0; k < 4; ++k) s += a[k * 4 + row] * b[c * 4 + k];
            r[c * 4 + row] = s;
        }
    return r;
}
function identity() { return new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]); }
function normalize(v) {
    var l = Math.hypot(v[0], v[1], v[2]);
    return [v[0] / l, v[1] / l, v[2] / l];
}
function cross(a, b) { return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]; }
function dot(a, b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
function lookAt(eye, at, up) {
    var f = normalize([at[0] - eye[0], at[1] - eye[1], at[2] - eye[2]]);
    var s = normalize(cross(f, up));
    var u = cross(s, f);
    return new Float32Array([s[0], u[0], -f[0], 0, s[1], u[1], -f[1], 0, s[2], u[2], -f[2], 0,
                             -dot(s, eye), -dot(u, eye), dot(f, eye), 1]);
}
function perspective(fovy, aspect, near, far) {
    var f = 1 / Math.tan(fovy * Math.PI / 360);
    return new Float32Array([f / aspect, 0, 0, 0, 0, f, 0, 0, 0, 0, (far + near) / (near - far), -1,
                             0, 0, 2 * far * near / (near - far), 0]);
}
function inverse(m) {  // Gauss-Jordan elimination with partial pivoting
    var a = [], i, j, k;
    for (i = 0; i < 4; ++i) {
        a.push([]);
        for (j = 0; j < 4; ++j) a[i].push(m[j * 4 + i]);
        for (j = 0; j < 4; ++j) a[i].push(i === j ? 1 : 0);
    }
    for (i = 0; i < 4; ++i) {
        var p = i;
        for (k = i + 1; k < 4; ++k) if (Math.abs(a[k][i]) > Math.abs(a[p][i])) p = k;
        var t = a[i]; a[i] = a[p]; a[p] = t;
        var d = a[i][i];
        for (j = 0; j < 8; ++j) a[i][j] /= d;
        for (k = 0; k < 4; ++k) {
            if (k === i) continue;
            var e = a[k][i];
            for (j = 0; j < 8; ++j) a[k][j] -= e * a[i][j];
        }
    }
    var r = new Float32Array(16);
    for (i = 0; i < 4; ++i) for (j = 0; j < 4; ++j) r[j * 4 + i] = a[i][j + 4];
    return r;
}

// --- the sphere: a tetrahedron, subdivided, pushed out to the unit sphere ---
var pointsArray = [];
function triangle(a, b, c) { pointsArray.push(a[0], a[1], a[2], 1, b[0], b[1], b[2], 1, c[0], c[1], c[2], 1); }
function mix(a, b) { return normalize([a[0] + b[0], a[1] + b[1], a[2] + b[2]]); }
function divideTriangle(a, b, c, count) {
    if (count > 0) {
        var ab = mix(a, b), ac = mix(a, c), bc = mix(b, c);
        divideTriangle(a, ab, ac, count - 1);
        divideTriangle(ab, b, bc, count - 1);
        divideTriangle(ac, bc, c, count - 1);
        divideTriangle(ab, bc, ac, count - 1);
    } else {
        triangle(a, b, c);
    }
}
function tetrahedron(n) {
    var va = normalize([0, 0, 1]), vb = normalize([0, 0.942809, -0.333333]),
        vc = normalize([-0.816497, -0.471405, -0.333333]), vd = normalize([0.816497, -0.471405, -0.333333]);
    divideTriangle(va, vc, vd, n);
    divideTriangle(va, vd, vb, n);
    divideTriangle(va, vb, vc, n);
    divideTriangle(vb, vd, vc, n);
}

function initSphere(n) {
    pointsArray = [];
    tetrahedron(n);
    g_vertexCount = pointsArray.length / 4;
    // The background quad goes after the sphere in the same buffer.
    pointsArray.push(-1, -1, 0.999, 1, 1, -1, 0.999, 1, -1, 1, 0.999, 1, 1, 1, 0.999, 1);
    var vBuffer = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, vBuffer);
    gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(pointsArray), gl.STATIC_DRAW);
    var vPosition = gl.getAttribLocation(g_program, 'a_Position');
    gl.vertexAttribPointer(vPosition, 4, gl.FLOAT, false, 0, 0);
    gl.enableVertexAttribArray(vPosition);
    g_dirty = true;
}

function initShaders(gl, vertexId, fragmentId) {
    function compile(type, id) {
        var shader = gl.createShader(type);
        gl.shaderSource(shader, document.getElementById(id).text);
        gl.compileShader(shader);
        return shader;
    }
    var program = gl.createProgram();
    gl.attachShader(program, compile(gl.VERTEX_SHADER, vertexId));
    gl.attachShader(program, compile(gl.FRAGMENT_SHADER, fragmentId));
    gl.linkProgram(program);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(program));
    return program;
}

function initTexture(gl) {
    var folder = params.get('cubemap') || '/textures/sky';
    var ext = params.get('ext') || 'jpg';
    var cubemap = ['posx', 'negx', 'posy', 'negy', 'posz', 'negz'].map(function (n) { return folder + '/' + n + '.' + ext; });
    gl.activeTexture(gl.TEXTURE0);
    var texture = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_CUBE_MAP, texture);
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MIN_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    for (var i = 0; i < 6; ++i) {
        var image = document.createElement('img');
        image.crossorigin = 'anonymous';
        image.textarget = gl.TEXTURE_CUBE_MAP_POSITIVE_X + i;
        image.onload = function (event) {
            var image = event.target;
            gl.activeTexture(gl.TEXTURE0);
            gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);  // posx..negz files are stored the GL way
            gl.texImage2D(image.textarget, 0, gl.RGB, gl.RGB, gl.UNSIGNED_BYTE, image);
            ++g_tex_ready;
            if (g_tex_ready === 6) performance.mark('peer-textures');
        };
        image.src = cubemap[i];
    }
    gl.uniform1i(gl.getUniformLocation(g_program, 'texMap'), 0);
}

var eye = [0, 0, 3];
function render() {
    gl.clearColor(0.09, 0.10, 0.12, 1.0);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    var V = lookAt(eye, [0, 0, 0], [0, 1, 0]);
    var P = perspective(45, gl.canvas.width / gl.canvas.height, 0.1, 10);
    var uM = gl.getUniformLocation(g_program, 'u_M'), uV = gl.getUniformLocation(g_program, 'u_V'),
        uP = gl.getUniformLocation(g_program, 'u_P'), uMtex = gl.getUniformLocation(g_program, 'u_Mtex'),
        uReflective = gl.getUniformLocation(g_program, 'reflective');
    // The sphere: model, view and projection as usual, M_tex = I.
    gl.uniformMatrix4fv(uM, false, identity());
    gl.uniformMatrix4fv(uV, false, V);
    gl.uniformMatrix4fv(uP, false, P);
    gl.uniformMatrix4fv(uMtex, false, identity());
    gl.uniform3fv(gl.getUniformLocation(g_program, 'eye'), eye);
    gl.uniform1i(uReflective, g_part === 3);
    gl.drawArrays(gl.TRIANGLES, 0, g_vertexCount);
    if (g_part >= 2) {
        // The background: NDC quad, identity matrices, M_tex = [(V^-1)3x3 0; 0 0] P^-1.
        var Vi = inverse(V);
        Vi[3] = Vi[7] = Vi[11] = Vi[12] = Vi[13] = Vi[14] = Vi[15] = 0;
        gl.uniformMatrix4fv(uV, false, identity());
        gl.uniformMatrix4fv(uP, false, identity());
        gl.uniformMatrix4fv(uMtex, false, mult(Vi, inverse(P)));
        gl.uniform1i(uReflective, false);
        gl.drawArrays(gl.TRIANGLE_STRIP, g_vertexCount, 4);
    }
}

function tick() {
    if (g_tex_ready >= 6 && g_dirty) {
        render();
        g_dirty = false;
        if (!g_drawn) {
            g_drawn = true;
            performance.mark('peer-first-frame');
            document.body.dataset.state = 'ready';
        }
    }
    requestAnimationFrame(tick);
}

window.onload = function init() {
    var canvas = document.getElementById('gl-canvas');
    gl = canvas.getContext('webgl2', {antialias: false});
    if (!gl) { document.body.dataset.state = 'error'; return; }
    g_part = Number(params.get('part') || 3);
    gl.viewport(0, 0, canvas.width, canvas.height);
    gl.enable(gl.DEPTH_TEST);
    gl.enable(gl.CULL_FACE);
    g_program = initShaders(gl, 'vertex-shader', 'fragment-shader');
    gl.useProgram(g_program);
    initSphere(Number(params.get('subdivisions') || 6));
    initTexture(gl);
    // For bench/run.mjs: draw on demand.
    window.bench = {
        gl: gl,
        setPart: function (p) { g_part = p; g_dirty = true; },
        setSubdivisions: function (n) { initSphere(n); },
        draw: render,
    };
    tick();
};
