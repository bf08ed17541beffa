/*
 * Generates rtrace_reference.txt: RTrace 8.4.2's own noise and texture results for a set of
 * cases, as exact bit patterns, for texture/tests/reference.rs to compare with.
 *
 * Not part of the build. To regenerate, from a copy of RTrace's sources built as in
 * ../shared/rtrace (make -f Makefile.ALL ...), link this file with every object but main.o:
 *
 *   gcc -O2 -std=gnu89 -w -fcommon -I. -c rtrace_reference.c
 *   gcc rtrace_reference.o $(ls *.o | grep -v -e main.o -e rtrace_reference.o) -lm -o ref
 *   (cd DIR && ./ref) > rtrace_reference.txt     # writes DIR/ref.pic, the image map
 *
 * Texture parameters are turned into RTrace's stored form here as texture.c does when
 * reading (fbm's omega, round's 1 - scale, the inverted and rescaled matrix, ...).
 */
#include "defs.h"
#include "extern.h"
char copyright[] = "";

static void bits(double x) { union { double d; unsigned long long u; } v; v.d = x; printf(" %016llx", v.u); }
static void bits3(double x, double y, double z) { bits(x); bits(y); bits(z); }

static rgb_struct map[256];
static surface_struct surf[2];

static surface_struct base_surface(void)
{
  surface_struct s;
  s.color.r = 0.3; s.color.g = 0.4; s.color.b = 0.5;
  s.diffuse.r = s.diffuse.g = s.diffuse.b = 0.6;
  s.specular.r = s.specular.g = s.specular.b = 0.2;
  s.transparent.r = s.transparent.g = s.transparent.b = 0.1;
  s.phong_factor = 20.0;
  s.diffuse_factor.r = s.diffuse_factor.g = s.diffuse_factor.b = 0.745;
  s.metal_factor.r = s.metal_factor.g = s.metal_factor.b = 0.3;
  s.emitter = FALSE; s.noshadow = FALSE;
  return s;
}

/* One texture: code, colour map flag, 8 parameters in file order, 16 matrix numbers. */
typedef struct { int code, with_map; double p[8]; double m[16]; } spec;

static texture_ptr make(spec *t)
{
  texture_ptr x = (texture_ptr) calloc(1, sizeof(texture_struct));
  int i, null = 1;
  rgb_ptr cmap = t->with_map ? map : NULL;
  for (i = 0; i < 16; i++) null = null && ABS(t->m[i]) < ROUNDOFF;
  if (!null) {
    xyzw_ptr w = (xyzw_ptr) calloc(4, sizeof(xyzw_struct)), inv = (xyzw_ptr) calloc(4, sizeof(xyzw_struct));
    for (i = 0; i < 4; i++) { w[i].x = t->m[4*i]; w[i].y = t->m[4*i+1]; w[i].z = t->m[4*i+2]; w[i].w = t->m[4*i+3]; }
    inverse_transform(w, inv);
    normalize_transform(inv);
    x->transf = inv;
  }
  x->type = t->code;
  switch (t->code) {
  case CHECKER_TYPE: { checker_ptr d = calloc(1, sizeof *d); d->surface_id = ROUND(t->p[0]) - 1; x->data = d; break; }
  case BLOTCH_TYPE: { blotch_ptr d = calloc(1, sizeof *d); d->scale = t->p[0]; d->surface_id = ROUND(t->p[1]) - 1; x->data = d; break; }
  case BUMP_TYPE: case DENTS_TYPE: case WRINKLES_TYPE: case GLOSS_TYPE: { bump_ptr d = calloc(1, sizeof *d); d->scale = t->p[0]; x->data = d; break; }
  case MARBLE_TYPE: case SPOTTED_TYPE: case AGATE_TYPE: case GRANITE_TYPE: { marble_ptr d = calloc(1, sizeof *d); d->color = cmap; x->data = d; break; }
  case FBM_TYPE: { fbm_ptr d = calloc(1, sizeof *d); d->offset = t->p[0]; d->scale = t->p[1]; d->lambda = t->p[3];
    d->omega = POWER(d->lambda, -0.5 - t->p[2]); d->threshold = t->p[4]; d->octaves = ROUND(t->p[5]); d->color = cmap; x->data = d; break; }
  case FBM_BUMP_TYPE: { fbm_bump_ptr d = calloc(1, sizeof *d); d->offset = t->p[0]; d->scale = t->p[1]; d->lambda = t->p[3];
    d->omega = POWER(d->lambda, -0.5 - t->p[2]); d->octaves = ROUND(t->p[4]); x->data = d; break; }
  case WOOD_TYPE: { wood_ptr d = calloc(1, sizeof *d);
    if (t->p[0] < 0.0) { d->color.r = 0.5; d->color.g = 0.5; d->color.b = 0.35; }
    else { d->color.r = t->p[0]; d->color.g = t->p[1]; d->color.b = t->p[2]; } x->data = d; break; }
  case ROUND_TYPE: { round_ptr d = calloc(1, sizeof *d); d->scale = 1.0 - t->p[0]; x->data = d; break; }
  case BOZO_TYPE: { bozo_ptr d = calloc(1, sizeof *d); d->turbulence = t->p[0]; d->color = cmap; x->data = d; break; }
  case RIPPLES_TYPE: case WAVES_TYPE: { ripples_ptr d = calloc(1, sizeof *d); d->frequency = t->p[0]; d->phase = t->p[1]; d->scale = t->p[2]; x->data = d; break; }
  case GRADIENT_TYPE: { gradient_ptr d = calloc(1, sizeof *d); d->turbulence = t->p[0];
    d->direction.x = t->p[1]; d->direction.y = t->p[2]; d->direction.z = t->p[3]; d->color = cmap; x->data = d; break; }
  case IMAGE_MAP_TYPE: { image_map_ptr d = calloc(1, sizeof *d); d->turbulence = t->p[0]; d->once = t->p[1] > ROUNDOFF;
    d->u = ROUND(t->p[2]); d->v = ROUND(t->p[3]); d->width = 5; d->height = 4; d->image = fopen("ref.pic", "rb"); x->data = d; break; }
  case BUMP3_TYPE: { bump3_ptr d = calloc(1, sizeof *d); d->scale = t->p[0]; d->size = t->p[1]; x->data = d; break; }
  }
  return x;
}

static void print_spec(spec *t)
{
  int i;
  printf("tex %d %d", t->code, t->with_map);
  for (i = 0; i < 8; i++) printf(" %.17g", t->p[i]);
  for (i = 0; i < 16; i++) printf(" %.17g", t->m[i]);
  printf("\n");
}

static void run(spec *list, int n, double px, double py, double pz, double nx, double ny, double nz)
{
  xyz_struct p, nn;
  surface_struct s = base_surface();
  texture_ptr head = NULL, last = NULL;
  int i;
  printf("case %.17g %.17g %.17g %.17g %.17g %.17g %d\n", px, py, pz, nx, ny, nz, n);
  for (i = 0; i < n; i++) {
    texture_ptr t = make(&list[i]);
    print_spec(&list[i]);
    if (last) last->next = t; else head = t;
    last = t;
  }
  p.x = px; p.y = py; p.z = pz; nn.x = nx; nn.y = ny; nn.z = nz;
  surface_texture(&p, &nn, &s, head);
  printf("out");
  bits3(p.x, p.y, p.z); bits3(nn.x, nn.y, nn.z);
  bits3(s.color.r, s.color.g, s.color.b); bits3(s.diffuse.r, s.diffuse.g, s.diffuse.b);
  bits3(s.specular.r, s.specular.g, s.specular.b); bits(s.phong_factor);
  printf("\n");
}

#define Z16 {0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0}

int main(void)
{
  int i, k, c;
  static double pts[][6] = {
    {0.37, 1.21, -2.53, 0.0, 0.6, 0.8},
    {-3.75, 0.0, 12.1, 0.0, 1.0, 0.0},
    {1234.5, -987.25, 55.5, 0.30151134457776363, -0.50251890762960605, 0.81034500000000004},
    {0.3, 0.2, 0.7, -0.48, 0.0, 0.8774964387392123},
  };
  spec one[] = {
    {0, 0, {0}, Z16}, {1, 0, {2}, Z16}, {2, 0, {0.3, 2}, Z16}, {3, 0, {0.7}, Z16},
    {4, 0, {0}, Z16}, {4, 1, {0}, Z16},
    {5, 0, {0.2, 0.6, 0.5, 2.0, 0.1, 4}, Z16}, {5, 1, {0.0, 1.0, 0.3, 2.2, 0.0, 3}, Z16},
    {6, 0, {0.1, 0.5, 0.3, 2.2, 3}, Z16}, {7, 0, {-1}, Z16}, {7, 0, {0.9, 0.2, 0.1}, Z16},
    {8, 0, {0.3}, Z16}, {9, 0, {0.0}, Z16}, {9, 0, {0.5}, Z16}, {9, 1, {0.2}, Z16},
    {10, 0, {3.0, 0.25, 0.8}, Z16}, {11, 0, {3.0, 0.25, 0.8}, Z16}, {12, 0, {0}, Z16}, {12, 1, {0}, Z16},
    {13, 0, {2.0}, Z16}, {14, 0, {0}, Z16}, {14, 1, {0}, Z16}, {15, 0, {0.4}, Z16}, {16, 0, {0}, Z16},
    {16, 1, {0}, Z16}, {17, 0, {0.0, 2.0, 0.5, 0.0}, Z16}, {17, 1, {0.4, -1.0, 0.3, 0.7}, Z16},
    {18, 0, {0.0, 0.0, 1, 3}, Z16}, {18, 0, {0.0, 1.0, 1, 3}, Z16}, {18, 0, {0.3, 0.0, 2, 1}, Z16},
    {19, 0, {0.8}, Z16}, {20, 0, {0.2, 0.05}, Z16},
  };
  spec pairs[][2] = {
    {{0, 0, {0}, {0.8, -0.6, 0, 1, 0.6, 0.8, 0, 2, 0, 0, 2, -1, 0, 0, 0, 1}}, {12, 0, {0}, {1, 0, 0, 0.5, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}},
    {{0, 0, {0}, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.1, 0, 0.2, 1}}, {12, 0, {0}, Z16}},
    {{0, 0, {0}, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0.5, 2}}, {12, 0, {0}, Z16}},
    {{0, 0, {0}, {2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 4}}, {16, 0, {0}, Z16}},
    {{8, 0, {0.5}, Z16}, {12, 0, {0}, Z16}},
    {{9, 0, {0.5}, Z16}, {17, 0, {0.0, 1.0, 1.0, 1.0}, Z16}},
    {{20, 0, {0.3, 0.1}, Z16}, {12, 0, {0}, Z16}},
    {{19, 0, {0.5}, Z16}, {1, 0, {2}, {1, 0, 0, 0.25, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}},
  };
  double checker_pts[][3] = {
    {0.5, 0.5, 0.5}, {1.5, 0.5, 0.5}, {0, 0, 0}, {-1.0, 0.5, 0.5}, {-0.5, 0.5, 0.5}, {-2.5, -0.5, 3.5},
  };
  FILE *pic = fopen("ref.pic", "wb");
  fputc(5, pic); fputc(0, pic); fputc(4, pic); fputc(0, pic);
  for (i = 0; i < 60; i++) fputc((i * 37 + 11) & 255, pic);
  fclose(pic);
  image_format_offset = 4;
  for (k = 0; k < 256; k++) {
    map[k].r = ((k * 7) % 256) / 255.0; map[k].g = ((k * 13) % 256) / 255.0; map[k].b = (255 - k) / 255.0;
  }
  surf[0] = base_surface();
  surf[1].color.r = 0.9; surf[1].color.g = 0.1; surf[1].color.b = 0.7;
  surf[1].diffuse.r = surf[1].diffuse.g = surf[1].diffuse.b = 0.5;
  surf[1].specular.r = surf[1].specular.g = surf[1].specular.b = 0.4;
  surf[1].transparent.r = surf[1].transparent.g = surf[1].transparent.b = 0.3;
  surf[1].phong_factor = 50.0;
  surf[1].diffuse_factor.r = surf[1].diffuse_factor.g = surf[1].diffuse_factor.b = 0.154;
  surf[1].metal_factor.r = surf[1].metal_factor.g = surf[1].metal_factor.b = 0.9;
  surf[1].emitter = TRUE; surf[1].noshadow = TRUE;
  surface = (surface_ptr *) calloc(2, sizeof(surface_ptr));
  surface[0] = &surf[0]; surface[1] = &surf[1];
  surfaces = 2;

  psrand(1L);
  init_texture();

  for (i = 0; i < WAVES_MAX; i++) {
    printf("wave"); bits3(wave.source[i].x, wave.source[i].y, wave.source[i].z); bits(wave.frequency[i]); printf("\n");
  }
  for (i = 0; i < 40; i++) {
    xyz_struct p, v;
    p.x = -7.3 + 0.913 * i; p.y = 3.1 - 0.37 * i * (i % 3); p.z = 0.05 * i * i - 20.0;
    if (i == 39) { p.x = -2.0e9; p.y = 5.0e8; p.z = -1.0; }
    printf("noise %.17g %.17g %.17g", p.x, p.y, p.z);
    bits(black_noise(&p));
    black_noise2(&p, &v); bits3(v.x, v.y, v.z);
    bits(fbm_noise(&p, 0.35, 2.1, 5));
    fbm_noise2(&p, 0.35, 2.1, 5, &v); bits3(v.x, v.y, v.z);
    bits(turbulence(&p)); bits(marble_noise(&p)); bits(cycloidal(p.x));
    printf("\n");
  }
  for (c = 0; c < (int) (sizeof one / sizeof one[0]); c++)
    for (i = 0; i < 4; i++)
      run(&one[c], 1, pts[i][0], pts[i][1], pts[i][2], pts[i][3], pts[i][4], pts[i][5]);
  for (i = 0; i < (int) (sizeof checker_pts / sizeof checker_pts[0]); i++)
    run(&one[1], 1, checker_pts[i][0], checker_pts[i][1], checker_pts[i][2], 0.0, 0.6, 0.8);
  for (c = 0; c < (int) (sizeof pairs / sizeof pairs[0]); c++)
    for (i = 0; i < 4; i++)
      run(pairs[c], 2, pts[i][0], pts[i][1], pts[i][2], pts[i][3], pts[i][4], pts[i][5]);
  return 0;
}
