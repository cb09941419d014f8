//VTK::System::Dec
//VTK::Output::Dec
//WVC::Gradient::Dec
// Distance-field accelerated ray casting of the endoscopic view (paper section 6).
// One ray per pixel from the near plane, clipped to the volume box (voxel index space).
// Where the distance field says the wall is far, the ray jumps ahead by a safe whole number
// of steps; elsewhere it samples the CT, classifies through the transfer function, shades
// (central-difference gradient, headlight Phong) and composites front to back until the
// opacity reaches 0.99. Samples always lie on the same grid t = tEnter + k * step, so an
// image with skipping equals the one without wherever the skipped samples are transparent.
// The depth where the accumulated opacity reaches 0.5 goes to gl_FragDepth (paper Eq. 3, via
// the projection), placed within the step where it does, so that the surface a pick, an
// overlay or a measurement sees does not move with the ray step.

in vec2 ndcXY;

// Fine steps between looks at the distance field once a jump fell short (any value keeps the
// image exact; it only trades distance-field reads against missed jumps).
#define SKIP_RECHECK_STEPS 2

uniform mat4 u_ndcToWorld;       // inverse of the camera's world -> NDC matrix
uniform mat4 u_worldToNdc;       // the camera's world -> NDC matrix
uniform mat4 u_worldToIndex;     // world (mm) -> voxel index space of the volume
uniform mat3 u_indexGradToWorld; // index-space gradient -> world gradient
uniform mat3 u_indexToWorld;     // index-space offset -> world offset (mm)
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

uniform float u_gradientUnit;    // HU per level of u_gradient
uniform float u_gradientZero;    // the level of a zero difference

uniform sampler3D u_ct;       // R16: (HU + 32768) / 65535, linear filtering
uniform sampler3D u_gradient; // RGB10_A2: per-voxel central differences, linear filtering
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

// A lower bound of the distance (mm) from `index` to the nearest non-lumen voxel centre: the
// distance stored at the nearest voxel (floored) less how far `index` lies from that voxel.
float wallDistanceMm(vec3 index)
{
  vec3 v = clamp(floor(index + 0.5), vec3(0.0), u_dims - 1.0);
  float stored = texelFetch(u_distance, ivec3(v), 0).r * 255.0 * u_skipUnit;
  return stored - length(u_indexToWorld * (index - v));
}

vec3 shade(vec3 index, vec3 color, vec3 rayDir)
{
  // Central differences of the filtered CT. Filtering the per-voxel differences gives the same
  // in one read; the mapper defines GRADIENT_TEXTURE where that texture fitted.
#ifdef GRADIENT_TEXTURE
  vec3 g = (texture(u_gradient, (index + 0.5) / u_dims).rgb * 1023.0 - u_gradientZero) *
           u_gradientUnit;
#else
  vec3 g = vec3(sampleHu(index + vec3(1.0, 0.0, 0.0)) - sampleHu(index - vec3(1.0, 0.0, 0.0)),
                sampleHu(index + vec3(0.0, 1.0, 0.0)) - sampleHu(index - vec3(0.0, 1.0, 0.0)),
                sampleHu(index + vec3(0.0, 0.0, 1.0)) - sampleHu(index - vec3(0.0, 0.0, 1.0)));
#endif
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

// The ray being cast: index-space origin and direction (per mm), its span, the sample index
// k (samples lie at t = tEnter + k * u_step) and the iterations left.
vec3 g_o;
vec3 g_d;
float g_tEnter;
float g_tExit;
int g_k;
int g_budget;
float g_foundHu;  // HU at g_k when fineSearch() found a sample that can be visible
float g_beforeHu; // HU at g_k - 1 then, where fineSearch() read it (else kUnknownHu)
const float kUnknownHu = 1.0e30;

float sampleT()
{
  return g_tEnter + float(g_k) * u_step;
}

// Jump phase: distance-field reads only, while the wall is far enough. From a sample whose
// safe reach is r >= 0 (the ball of radius r around it holds no sample that can be visible),
// that sample and every one up to r ahead are skipped.
void jumpWhileFar()
{
  for (; g_budget > 0; --g_budget)
  {
    float t = sampleT();
    if (t > g_tExit)
      return;
    float reach = wallDistanceMm(g_o + t * g_d) - u_skipMargin;
    if (reach < 0.0)
      return;
    g_k += int(reach / u_step) + 1;
  }
}

// Fine phase: one CT sample per step until one can be visible (returns 1); every few steps a
// look at the distance field returns 2 when the wall is far again; 0 at the end of the ray.
int fineSearch()
{
  g_foundHu = kUnknownHu;
  for (int n = 1; g_budget > 0; --g_budget, ++n)
  {
    float t = sampleT();
    if (t > g_tExit)
      return 0;
    vec3 p = g_o + t * g_d;
    g_beforeHu = g_foundHu;
    g_foundHu = sampleHu(p);
    if (g_foundHu > u_firstVisibleHu)
      return 1;
    g_k += 1;
    if (u_skipping != 0 && n % SKIP_RECHECK_STEPS == 0 &&
        wallDistanceMm(p + u_step * g_d) - u_skipMargin >= 0.0)
      return 2;
  }
  return 0;
}

// Advances g_k to the next sample that can be visible; false at the end of the ray.
bool findVisibleSample()
{
  while (g_budget > 0)
  {
    if (u_skipping != 0)
      jumpWhileFar();
    int result = fineSearch();
    if (result != 2)
      return result == 1;
  }
  return false;
}

// The offset from g_k's position (g_k: the first sample found that can be visible) of the
// point one step past where the CT crosses the first visible HU just before g_k (linear
// between the two samples around the crossing). These come from the fixed grid: without
// skipping the crossing lies between g_k - 1 and g_k; a jump that skipped a faint
// partial-volume sample before g_k is caught by looking up to SURFACE_LOOKBACK samples back,
// so both give the same offset.
#define SURFACE_LOOKBACK 3
float surfaceOffset()
{
  float t = sampleT();
  float after = g_foundHu;
  for (int back = 1; back <= SURFACE_LOOKBACK && g_k - back >= 0; ++back)
  {
    float before = back == 1 && g_beforeHu != kUnknownHu ? g_beforeHu
                                                         : sampleHu(g_o + (t - u_step) * g_d);
    if (before <= u_firstVisibleHu)
    {
      float f = after > before ? (u_firstVisibleHu - before) / (after - before) : 1.0;
      return (clamp(f, 0.0, 1.0) - float(back) + 1.0) * u_step;
    }
    after = before;
    t -= u_step;
  }
  return 0.0;
}

// Composites the run of visible samples from g_k on, front to back, each shifted by
// surfaceOffset(): the run starts a step into the wall wherever the grid happens to fall
// (unshifted, the grid's spheres around the camera show as rings on the wall). Stops at a
// transparent sample after the first, at opacity 0.99 or at the end of the ray; always
// advances g_k past its first sample.
void compositeRun(inout vec4 acc, inout float hitT, vec3 rayDir)
{
  float offset = surfaceOffset();
  for (int n = 0; g_budget > 0; --g_budget, ++n)
  {
    float t = sampleT() + offset;
    if (t > g_tExit)
    {
      g_budget = 0; // the ray is done (the shifted run can end past g_k's own exit test)
      return;
    }
    vec3 p = g_o + t * g_d;
    vec4 c = classify(sampleHu(p));
    if (c.a <= 0.0 && n > 0)
      return;
    g_k += 1;
    if (c.a <= 0.0)
      continue;
    float a = 1.0 - pow(1.0 - min(c.a, 0.9999), u_step / u_opacityUnit);
    vec3 rgb = shade(p, c.rgb, rayDir);
    float before = acc.a;
    acc.rgb += (1.0 - acc.a) * a * rgb;
    acc.a += (1.0 - acc.a) * a;
    if (hitT < 0.0 && acc.a >= 0.5)
    {
      // The sample stands for the step before it (a run's first sample lies one step past
      // the wall's first visible HU): where in that step its opacity brings acc to 0.5.
      float need = (0.5 - before) / (1.0 - before);
      hitT = t - u_step + u_step * clamp(log(1.0 - need) / log(1.0 - a), 0.0, 1.0);
    }
    if (acc.a >= 0.99)
      return;
  }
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
  g_o = (u_worldToIndex * vec4(pNear.xyz, 1.0)).xyz;
  g_d = (u_worldToIndex * vec4(rayDir, 0.0)).xyz; // voxels per mm along the ray
  vec2 span = clipToBox(g_o, g_d);
  g_tEnter = max(span.x, 0.0);
  g_tExit = min(span.y, tFar);
  if (g_tEnter > g_tExit)
    discard;

  // Search and composite are separate loops, so that neighbouring rays (which the GPU or
  // llvmpipe runs in lockstep) do not pay for each other's shading.
  vec4 acc = vec4(0.0);
  float hitT = -1.0;
  g_k = 0;
  g_budget = u_maxIterations;
  while (g_budget > 0 && acc.a < 0.99 && sampleT() <= g_tExit)
  {
    if (!findVisibleSample())
      break;
    compositeRun(acc, hitT, rayDir);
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
