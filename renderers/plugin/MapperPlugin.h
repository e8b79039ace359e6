/* VoxLab mapper plugins, API version 1.
 *
 * A mapper plugin is a shared library that exports one C function,
 *
 *     VOXLAB_PLUGIN_EXPORT const struct voxlab_mapper_v1* voxlab_mapper_plugin_v1(void);
 *
 * returning a description of one volume mapper that lives as long as the library: its id, its
 * label, the modes it renders, whether it honours the cutting plane, and a factory for a
 * vtkVolumeMapper. VoxLab loads plugins from <prefix>/lib/voxlab/plugins (next to the binary:
 * <bin>/../lib/voxlab/plugins) and from the folders and files in VOXLAB_PLUGIN_PATH
 * (colon-separated); its own ray caster and VTK's mappers are registered through this same
 * structure. docs/plugins.md shows a complete example (examples/mapper-plugin/).
 *
 * This header is self-contained: it needs no VoxLab header and no VTK header, so a plugin builds
 * against an installed copy of it (<prefix>/include/voxlab/MapperPlugin.h) and VTK. The plugin
 * must link the same VTK (9.1) as VoxLab, since the mapper it returns is used by VoxLab's VTK.
 *
 * Rules of the interface:
 * - `api_version` must be VOXLAB_MAPPER_PLUGIN_API_VERSION of the header it was built with;
 *   VoxLab refuses other versions (with a message naming the file) instead of guessing.
 * - `create` returns a new mapper with a reference count of 1 (what vtkXxx::New() returns);
 *   VoxLab takes that reference. It may return NULL, which VoxLab reports.
 * - `configure` is called on every technique change (mode, step, plane) before a frame; it
 *   returns 1 when the mapper renders the technique's mode and 0 when it renders its fallback.
 * - Strings are UTF-8 and stay valid while the library is loaded. No C++ exception may leave a
 *   function of this interface.
 * A future, incompatible interface gets a new entry symbol (voxlab_mapper_plugin_v2), so one
 * library can offer both.
 */
#ifndef VOXLAB_MAPPER_PLUGIN_H
#define VOXLAB_MAPPER_PLUGIN_H

#define VOXLAB_MAPPER_PLUGIN_API_VERSION 1
#define VOXLAB_MAPPER_PLUGIN_ENTRY "voxlab_mapper_plugin_v1"

#if defined(_WIN32)
#define VOXLAB_PLUGIN_EXPORT __declspec(dllexport)
#else
#define VOXLAB_PLUGIN_EXPORT __attribute__((visibility("default")))
#endif

#ifdef __cplusplus
class vtkImageData;
class vtkVolumeMapper;
extern "C" {
#else
typedef struct vtkImageData vtkImageData;
typedef struct vtkVolumeMapper vtkVolumeMapper;
#endif

/* The rendering modes a side of the view can ask for (VoxLab's `--mode` names in brackets). */
enum voxlab_mode {
  VOXLAB_MODE_SLICER = 0,     /* slicer: the value at the cutting plane */
  VOXLAB_MODE_MIP = 1,        /* mip: maximum intensity */
  VOXLAB_MODE_MINIP = 2,      /* minip: minimum intensity */
  VOXLAB_MODE_COMPOSITE = 3,  /* composite: 1D transfer function, front to back */
  VOXLAB_MODE_ISOSURFACE = 4, /* iso: first crossing of the iso value */
  VOXLAB_MODE_LEVOY = 5       /* levoy: gradient-magnitude opacity weighting */
};
#define VOXLAB_MODE_COUNT 6
#define VOXLAB_MODE_BIT(mode) (1u << (unsigned)(mode))

/* What a side asks of its mapper, filled by VoxLab before `create` and `configure`. */
struct voxlab_technique_v1 {
  int mode;                       /* enum voxlab_mode */
  double sample_distance;         /* world units between samples along a ray, > 0 */
  int interactive_adjust;         /* 1: coarser image and step while the camera moves */
  double interactive_step_factor; /* step multiplier while the camera moves, >= 1 */
  int threads;                    /* worker threads to use; 0: all cores */
  int cut_plane;                  /* 1: the cutting plane is on */
  double plane_point[3];          /* world coordinates */
  double plane_normal[3];         /* the side it points to keeps `mode` */
  int back_mode;                  /* enum voxlab_mode behind the plane */
  float iso_value;                /* NaN: VoxLab derives it from the transfer function */
  vtkImageData* input;            /* the volume, or NULL before one is loaded */
  const void* host_technique;     /* VoxLab's own settings, for its built-in mappers: ignore */
};

/* A number a user may set on the mapper (shown by `voxlab mappers`). */
struct voxlab_setting_v1 {
  const char* key;         /* [a-z0-9_]+ */
  const char* label;       /* a few words */
  const char* description; /* one line */
  double default_value;
  double min_value;
  double max_value;
};

struct voxlab_mapper_v1 {
  int api_version;         /* VOXLAB_MAPPER_PLUGIN_API_VERSION */
  const char* id;          /* `--mapper` name: [a-z0-9_-]+, unique among the loaded mappers */
  const char* label;       /* the view pickers' text, e.g. "Average intensity (example)" */
  const char* description; /* one line for tooltips and `voxlab mappers` */
  unsigned modes;          /* VOXLAB_MODE_BIT(mode) of every mode it renders */
  const char* fallback;    /* what it renders for any other mode, e.g. "composite" */
  int cut_plane;           /* 1: it honours the cutting plane with a mode per side */
  vtkVolumeMapper* (*create)(const struct voxlab_technique_v1* technique);
  int (*configure)(vtkVolumeMapper* mapper, const struct voxlab_technique_v1* technique);
  const struct voxlab_setting_v1* settings; /* may be NULL */
  int setting_count;
  /* Returns 1 when the key is known and the value in range; may be NULL without settings. */
  int (*set_setting)(vtkVolumeMapper* mapper, const char* key, double value);
};

typedef const struct voxlab_mapper_v1* (*voxlab_mapper_plugin_entry_v1)(void);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* VOXLAB_MAPPER_PLUGIN_H */
