//VTK::System::Dec
//VTK::Output::Dec
// Distance-field accelerated ray casting of the endoscopic view (paper section 6).
// One ray per pixel from the near plane, clipped to the volume box (voxel index space).
// Where the distance field says the wall is far, the ray jumps ahead by a safe whole number
// of steps; elsewhere it samples the CT, classifies through the transfer function, shades
// (central-difference gradient, headlight Phong) and composites front to back until the
// opacity reaches 0.99. Samples always lie on the same grid t = tEnter + k * step, so an
// image with skipping equals the one without wherever the skipped samples are transparent.
// The depth of the first opaque hit goes to gl_FragDepth (paper Eq. 3, via the projection).

in vec2 ndcXY;

// Fine steps between looks at the distance field once a jump fell short (any value keeps the
// image exact; it only trades distance-field reads against missed jumps).
#define SKIP_RECHECK_STEPS 2

uniform mat4 u_ndcToWorld;       // inverse of the camera's world -> NDC matrix
uniform mat4 u_worldToNdc;       // the camera's world -> NDC matrix
uniform mat4 u_worldToIndex;     // world (mm) -> voxel index space of the volume
uniform mat3 u_indexGradToWorld; // index-space gradient -> world gradient
uniform vec3 u_dims;             // voxels per axis
uniform float u_step;            // sample distance, world mm
uniform int u_skipping;          // 1: use the distance field
uniform float u_skipUnit;        // mm per distance-field unit (the smallest spacing)
uniform float u_skipMargin;      // mm kept back from the wall by every jump
uniform int u_maxIterations;
uniform float u_opacityUnit;     // scalar opacity unit distance (mm)
uniform vec2 u_tfRange;          // HU at the first and last texel centre of u_tf
uniform float u_tfSize;          // texels in u_tf
uniform float u_firstVisibleHu;  // samples at or below this HU are transparent
uniform float u_ambient;
uniform float u_diffuse;
uniform float u_specular;
uniform float u_specularPower;

uniform sampler3D u_ct;       // R16: (HU + 32768) / 65535, linear filtering
uniform sampler3D u_distance; // R8: voxels to the wall, nearest filtering (texelFetch)
uniform sampler1D u_tf;       // RGBA transfer function over u_tfRange

float sampleHu(vec3 index)
{
  return texture(u_ct, (index + 0.5) / u_dims).r * 65535.0 - 32768.0;
}

vec4 classify(float hu)
{
  float f = clamp((hu - u_tfRange.x) / (u_tfRange.y - u_tfRange.x), 0.0, 1.0);
  return texture(u_tf, (f * (u_tfSize - 1.0) + 0.5) / u_tfSize);
}

float wallDistanceMm(vec3 index)
{
  ivec3 v = ivec3(clamp(floor(index + 0.5), vec3(0.0), u_dims - 1.0));
  return texelFetch(u_distance, v, 0).r * 255.0 * u_skipUnit;
}

vec3 shade(vec3 index, vec3 color, vec3 rayDir)
{
  vec3 g = vec3(sampleHu(index + vec3(1.0, 0.0, 0.0)) - sampleHu(index - vec3(1.0, 0.0, 0.0)),
                sampleHu(index + vec3(0.0, 1.0, 0.0)) - sampleHu(index - vec3(0.0, 1.0, 0.0)),
                sampleHu(index + vec3(0.0, 0.0, 1.0)) - sampleHu(index - vec3(0.0, 0.0, 1.0)));
  vec3 gw = u_indexGradToWorld * g;
  float len = length(gw);
  // Headlight: light and view both along -rayDir; two-sided, so the sign does not matter.
  float nDotL = len > 0.0 ? abs(dot(gw / len, rayDir)) : 0.0;
  return u_ambient * color + u_diffuse * nDotL * color +
         vec3(u_specular * pow(nDotL, u_specularPower));
}

// Entry and exit ray parameters of the box [0, dims - 1] in index space; tEnter > tExit
// when the ray misses it.
vec2 clipToBox(vec3 o, vec3 d)
{
  vec3 inv = 1.0 / d; // +-inf for axis-parallel rays, which the min/max below handle
  vec3 t0 = (vec3(0.0) - o) * inv;
  vec3 t1 = (u_dims - 1.0 - o) * inv;
  vec3 tMin = min(t0, t1);
  vec3 tMax = max(t0, t1);
  return vec2(max(max(tMin.x, tMin.y), tMin.z), min(min(tMax.x, tMax.y), tMax.z));
}

void main()
{
  vec4 pNear = u_ndcToWorld * vec4(ndcXY, -1.0, 1.0);
  vec4 pFar = u_ndcToWorld * vec4(ndcXY, 1.0, 1.0);
  pNear /= pNear.w;
  pFar /= pFar.w;
  vec3 rayDir = pFar.xyz - pNear.xyz;
  float tFar = length(rayDir);
  rayDir /= tFar;
  vec3 o = (u_worldToIndex * vec4(pNear.xyz, 1.0)).xyz;
  vec3 d = (u_worldToIndex * vec4(rayDir, 0.0)).xyz; // voxels per mm along the ray
  vec2 span = clipToBox(o, d);
  float tEnter = max(span.x, 0.0);
  float tExit = min(span.y, tFar);
  if (tEnter > tExit)
    discard;

  // Two phases per stretch of the ray, so that neighbouring rays (which the GPU or llvmpipe
  // runs in lockstep) do not pay for each other's shading: search for the first sample that
  // can be visible (jumping by the distance field where allowed), then composite the visible
  // run, back to searching at the next transparent sample.
  vec4 acc = vec4(0.0);
  float hitT = -1.0;
  int k = 0;
  int budget = u_maxIterations;
  while (budget > 0 && acc.a < 0.99)
  {
    bool found = false;
    while (budget > 0)
    {
      // Jump phase: distance-field reads only, while the wall is far enough.
      if (u_skipping != 0)
      {
        for (; budget > 0; --budget)
        {
          float t = tEnter + float(k) * u_step;
          if (t > tExit)
            break;
          float jump = wallDistanceMm(o + t * d) - u_skipMargin;
          if (jump < u_step)
            break;
          k += int(jump / u_step);
        }
      }
      // Fine phase: one CT sample per step until one can be visible; every few steps a look
      // at the distance field sends the ray back to jumping when the wall is far again.
      bool jumpAgain = false;
      for (int n = 1; budget > 0; --budget, ++n)
      {
        float t = tEnter + float(k) * u_step;
        if (t > tExit)
          break;
        vec3 p = o + t * d;
        if (sampleHu(p) > u_firstVisibleHu)
        {
          found = true;
          break;
        }
        k += 1;
        if (u_skipping != 0 && n % SKIP_RECHECK_STEPS == 0 &&
            wallDistanceMm(p + u_step * d) - u_skipMargin >= u_step)
        {
          jumpAgain = true;
          break;
        }
      }
      if (!jumpAgain)
        break;
    }
    if (!found)
      break;
    for (; budget > 0; --budget)
    {
      float t = tEnter + float(k) * u_step;
      if (t > tExit)
        break;
      vec3 p = o + t * d;
      vec4 c = classify(sampleHu(p));
      if (c.a <= 0.0)
        break;
      float a = 1.0 - pow(1.0 - min(c.a, 0.9999), u_step / u_opacityUnit);
      vec3 rgb = shade(p, c.rgb, rayDir);
      acc.rgb += (1.0 - acc.a) * a * rgb;
      acc.a += (1.0 - acc.a) * a;
      if (hitT < 0.0 && acc.a >= 0.5)
        hitT = t;
      k += 1;
      if (acc.a >= 0.99)
        break;
    }
    if (tEnter + float(k) * u_step > tExit)
      break;
  }
  if (acc.a <= 0.0)
    discard;

  float depth = 1.0;
  if (hitT >= 0.0)
  {
    vec4 clip = u_worldToNdc * vec4(pNear.xyz + hitT * rayDir, 1.0);
    depth = clamp(0.5 * clip.z / clip.w + 0.5, 0.0, 1.0);
  }
  gl_FragDepth = depth;
  gl_FragData[0] = vec4(acc.rgb, acc.a); // premultiplied: blended with ONE, ONE_MINUS_SRC_ALPHA
}
