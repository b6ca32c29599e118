<?xml version="1.0" encoding="UTF-8"?>
<!-- gl_state.xml: the state glGet answers, which gl.xml names (the GetPName group) but
     whose value types and counts it does not give. Written from the OpenGL 4.6
     specification's state tables (chapter 23) and its compatibility profile's, by hand.

     <state name> is a gl.xml enum; type says how it is asked and printed:
       bool (glGetBooleanv), int, enum (a value of an enum, printed by name), bitmask,
       name (an object name) (glGetIntegerv), int64 (glGetInteger64v), float (glGetFloatv);
     count is the number of values, or the state whose value is that number;
     indexed names the state whose value is the number of indices glGet*i_v answers it for
     (the drawable's viewports, draw buffers, buffer binding points), or is that number;
     plain="no": glGet*v without an index refuses it, so it is asked per index only.
     Not here yet: per-object state (textures, buffers, programs), per texture unit state,
     and GL_TIMESTAMP (it changes between two queries). -->
<states>
  <table name="Transformation">
    <state name="GL_VIEWPORT" type="float" count="4" indexed="GL_MAX_VIEWPORTS"/>
    <state name="GL_DEPTH_RANGE" type="float" count="2" indexed="GL_MAX_VIEWPORTS"/>
    <state name="GL_DEPTH_CLAMP" type="bool" count="1"/>
    <state name="GL_CLIP_ORIGIN" type="enum" count="1"/>
    <state name="GL_CLIP_DEPTH_MODE" type="enum" count="1"/>
    <state name="GL_TRANSFORM_FEEDBACK_BINDING" type="name" count="1"/>
  </table>
  <table name="Coloring">
    <state name="GL_CLAMP_READ_COLOR" type="enum" count="1"/>
    <state name="GL_PROVOKING_VERTEX" type="enum" count="1"/>
  </table>
  <table name="Rasterization">
    <state name="GL_RASTERIZER_DISCARD" type="bool" count="1"/>
    <state name="GL_POINT_SIZE" type="float" count="1"/>
    <state name="GL_POINT_FADE_THRESHOLD_SIZE" type="float" count="1"/>
    <state name="GL_POINT_SPRITE_COORD_ORIGIN" type="enum" count="1"/>
    <state name="GL_PROGRAM_POINT_SIZE" type="bool" count="1"/>
    <state name="GL_LINE_WIDTH" type="float" count="1"/>
    <state name="GL_LINE_SMOOTH" type="bool" count="1"/>
    <state name="GL_CULL_FACE" type="bool" count="1"/>
    <state name="GL_CULL_FACE_MODE" type="enum" count="1"/>
    <state name="GL_FRONT_FACE" type="enum" count="1"/>
    <state name="GL_POLYGON_SMOOTH" type="bool" count="1"/>
    <state name="GL_POLYGON_MODE" type="enum" count="2"/>
    <state name="GL_POLYGON_OFFSET_FACTOR" type="float" count="1"/>
    <state name="GL_POLYGON_OFFSET_UNITS" type="float" count="1"/>
    <state name="GL_POLYGON_OFFSET_POINT" type="bool" count="1"/>
    <state name="GL_POLYGON_OFFSET_LINE" type="bool" count="1"/>
    <state name="GL_POLYGON_OFFSET_FILL" type="bool" count="1"/>
  </table>
  <table name="Multisampling">
    <state name="GL_MULTISAMPLE" type="bool" count="1"/>
    <state name="GL_SAMPLE_ALPHA_TO_COVERAGE" type="bool" count="1"/>
    <state name="GL_SAMPLE_ALPHA_TO_ONE" type="bool" count="1"/>
    <state name="GL_SAMPLE_COVERAGE" type="bool" count="1"/>
    <state name="GL_SAMPLE_COVERAGE_VALUE" type="float" count="1"/>
    <state name="GL_SAMPLE_COVERAGE_INVERT" type="bool" count="1"/>
    <state name="GL_SAMPLE_SHADING" type="bool" count="1"/>
    <state name="GL_MIN_SAMPLE_SHADING_VALUE" type="float" count="1"/>
    <state name="GL_SAMPLE_MASK" type="bool" count="1"/>
  </table>
  <table name="Textures (the active unit)">
    <state name="GL_ACTIVE_TEXTURE" type="enum" count="1"/>
    <state name="GL_TEXTURE_BINDING_1D" type="name" count="1"/>
    <state name="GL_TEXTURE_BINDING_2D" type="name" count="1"/>
    <state name="GL_TEXTURE_BINDING_3D" type="name" count="1"/>
    <state name="GL_TEXTURE_BINDING_1D_ARRAY" type="name" count="1"/>
    <state name="GL_TEXTURE_BINDING_2D_ARRAY" type="name" count="1"/>
    <state name="GL_TEXTURE_BINDING_RECTANGLE" type="name" count="1"/>
    <state name="GL_TEXTURE_BINDING_BUFFER" type="name" count="1"/>
    <state name="GL_TEXTURE_BINDING_CUBE_MAP" type="name" count="1"/>
    <state name="GL_TEXTURE_BINDING_CUBE_MAP_ARRAY" type="name" count="1"/>
    <state name="GL_TEXTURE_BINDING_2D_MULTISAMPLE" type="name" count="1"/>
    <state name="GL_TEXTURE_BINDING_2D_MULTISAMPLE_ARRAY" type="name" count="1"/>
    <state name="GL_SAMPLER_BINDING" type="name" count="1"/>
    <state name="GL_TEXTURE_CUBE_MAP_SEAMLESS" type="bool" count="1"/>
  </table>
  <table name="Pixel operations">
    <state name="GL_SCISSOR_TEST" type="bool" count="1"/>
    <state name="GL_SCISSOR_BOX" type="int" count="4" indexed="GL_MAX_VIEWPORTS"/>
    <state name="GL_STENCIL_TEST" type="bool" count="1"/>
    <state name="GL_STENCIL_FUNC" type="enum" count="1"/>
    <state name="GL_STENCIL_VALUE_MASK" type="int" count="1"/>
    <state name="GL_STENCIL_REF" type="int" count="1"/>
    <state name="GL_STENCIL_FAIL" type="enum" count="1"/>
    <state name="GL_STENCIL_PASS_DEPTH_FAIL" type="enum" count="1"/>
    <state name="GL_STENCIL_PASS_DEPTH_PASS" type="enum" count="1"/>
    <state name="GL_STENCIL_BACK_FUNC" type="enum" count="1"/>
    <state name="GL_STENCIL_BACK_VALUE_MASK" type="int" count="1"/>
    <state name="GL_STENCIL_BACK_REF" type="int" count="1"/>
    <state name="GL_STENCIL_BACK_FAIL" type="enum" count="1"/>
    <state name="GL_STENCIL_BACK_PASS_DEPTH_FAIL" type="enum" count="1"/>
    <state name="GL_STENCIL_BACK_PASS_DEPTH_PASS" type="enum" count="1"/>
    <state name="GL_DEPTH_TEST" type="bool" count="1"/>
    <state name="GL_DEPTH_FUNC" type="enum" count="1"/>
    <state name="GL_BLEND" type="bool" count="1"/>
    <state name="GL_BLEND_SRC_RGB" type="enum" count="1" indexed="GL_MAX_DRAW_BUFFERS"/>
    <state name="GL_BLEND_SRC_ALPHA" type="enum" count="1" indexed="GL_MAX_DRAW_BUFFERS"/>
    <state name="GL_BLEND_DST_RGB" type="enum" count="1" indexed="GL_MAX_DRAW_BUFFERS"/>
    <state name="GL_BLEND_DST_ALPHA" type="enum" count="1" indexed="GL_MAX_DRAW_BUFFERS"/>
    <state name="GL_BLEND_EQUATION_RGB" type="enum" count="1" indexed="GL_MAX_DRAW_BUFFERS"/>
    <state name="GL_BLEND_EQUATION_ALPHA" type="enum" count="1" indexed="GL_MAX_DRAW_BUFFERS"/>
    <state name="GL_BLEND_COLOR" type="float" count="4"/>
    <state name="GL_FRAMEBUFFER_SRGB" type="bool" count="1"/>
    <state name="GL_DITHER" type="bool" count="1"/>
    <state name="GL_COLOR_LOGIC_OP" type="bool" count="1"/>
    <state name="GL_LOGIC_OP_MODE" type="enum" count="1"/>
  </table>
  <table name="Framebuffer control">
    <state name="GL_COLOR_WRITEMASK" type="bool" count="4" indexed="GL_MAX_DRAW_BUFFERS"/>
    <state name="GL_DEPTH_WRITEMASK" type="bool" count="1"/>
    <state name="GL_STENCIL_WRITEMASK" type="int" count="1"/>
    <state name="GL_STENCIL_BACK_WRITEMASK" type="int" count="1"/>
    <state name="GL_COLOR_CLEAR_VALUE" type="float" count="4"/>
    <state name="GL_DEPTH_CLEAR_VALUE" type="float" count="1"/>
    <state name="GL_STENCIL_CLEAR_VALUE" type="int" count="1"/>
  </table>
  <table name="Framebuffers">
    <state name="GL_DRAW_FRAMEBUFFER_BINDING" type="name" count="1"/>
    <state name="GL_READ_FRAMEBUFFER_BINDING" type="name" count="1"/>
    <state name="GL_RENDERBUFFER_BINDING" type="name" count="1"/>
    <state name="GL_DRAW_BUFFER" type="enum" count="1"/>
    <state name="GL_DRAW_BUFFER0" type="enum" count="1"/>
    <state name="GL_READ_BUFFER" type="enum" count="1"/>
  </table>
  <table name="Pixels">
    <state name="GL_UNPACK_SWAP_BYTES" type="bool" count="1"/>
    <state name="GL_UNPACK_LSB_FIRST" type="bool" count="1"/>
    <state name="GL_UNPACK_IMAGE_HEIGHT" type="int" count="1"/>
    <state name="GL_UNPACK_SKIP_IMAGES" type="int" count="1"/>
    <state name="GL_UNPACK_ROW_LENGTH" type="int" count="1"/>
    <state name="GL_UNPACK_SKIP_ROWS" type="int" count="1"/>
    <state name="GL_UNPACK_SKIP_PIXELS" type="int" count="1"/>
    <state name="GL_UNPACK_ALIGNMENT" type="int" count="1"/>
    <state name="GL_PACK_SWAP_BYTES" type="bool" count="1"/>
    <state name="GL_PACK_LSB_FIRST" type="bool" count="1"/>
    <state name="GL_PACK_IMAGE_HEIGHT" type="int" count="1"/>
    <state name="GL_PACK_SKIP_IMAGES" type="int" count="1"/>
    <state name="GL_PACK_ROW_LENGTH" type="int" count="1"/>
    <state name="GL_PACK_SKIP_ROWS" type="int" count="1"/>
    <state name="GL_PACK_SKIP_PIXELS" type="int" count="1"/>
    <state name="GL_PACK_ALIGNMENT" type="int" count="1"/>
    <state name="GL_PIXEL_PACK_BUFFER_BINDING" type="name" count="1"/>
    <state name="GL_PIXEL_UNPACK_BUFFER_BINDING" type="name" count="1"/>
  </table>
  <table name="Vertex arrays and buffers">
    <state name="GL_VERTEX_ARRAY_BINDING" type="name" count="1"/>
    <state name="GL_ARRAY_BUFFER_BINDING" type="name" count="1"/>
    <state name="GL_ELEMENT_ARRAY_BUFFER_BINDING" type="name" count="1"/>
    <state name="GL_PRIMITIVE_RESTART" type="bool" count="1"/>
    <state name="GL_PRIMITIVE_RESTART_FIXED_INDEX" type="bool" count="1"/>
    <state name="GL_PRIMITIVE_RESTART_INDEX" type="int" count="1"/>
    <state name="GL_COPY_READ_BUFFER_BINDING" type="name" count="1"/>
    <state name="GL_COPY_WRITE_BUFFER_BINDING" type="name" count="1"/>
    <state name="GL_DRAW_INDIRECT_BUFFER_BINDING" type="name" count="1"/>
    <state name="GL_DISPATCH_INDIRECT_BUFFER_BINDING" type="name" count="1"/>
    <state name="GL_QUERY_BUFFER_BINDING" type="name" count="1"/>
    <state name="GL_SHADER_STORAGE_BUFFER_BINDING" type="name" count="1" indexed="GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS"/>
    <state name="GL_TRANSFORM_FEEDBACK_BUFFER_BINDING" type="name" count="1" indexed="GL_MAX_TRANSFORM_FEEDBACK_BUFFERS"/>
    <state name="GL_UNIFORM_BUFFER_BINDING" type="name" count="1" indexed="GL_MAX_UNIFORM_BUFFER_BINDINGS"/>
    <state name="GL_ATOMIC_COUNTER_BUFFER_BINDING" type="name" count="1" indexed="GL_MAX_ATOMIC_COUNTER_BUFFER_BINDINGS"/>
    <state name="GL_UNIFORM_BUFFER_START" type="int64" count="1" indexed="GL_MAX_UNIFORM_BUFFER_BINDINGS" plain="no"/>
    <state name="GL_UNIFORM_BUFFER_SIZE" type="int64" count="1" indexed="GL_MAX_UNIFORM_BUFFER_BINDINGS" plain="no"/>
    <state name="GL_SHADER_STORAGE_BUFFER_START" type="int64" count="1" indexed="GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS" plain="no"/>
    <state name="GL_SHADER_STORAGE_BUFFER_SIZE" type="int64" count="1" indexed="GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS" plain="no"/>
    <state name="GL_TRANSFORM_FEEDBACK_BUFFER_START" type="int64" count="1" indexed="GL_MAX_TRANSFORM_FEEDBACK_BUFFERS" plain="no"/>
    <state name="GL_TRANSFORM_FEEDBACK_BUFFER_SIZE" type="int64" count="1" indexed="GL_MAX_TRANSFORM_FEEDBACK_BUFFERS" plain="no"/>
    <state name="GL_ATOMIC_COUNTER_BUFFER_START" type="int64" count="1" indexed="GL_MAX_ATOMIC_COUNTER_BUFFER_BINDINGS" plain="no"/>
    <state name="GL_ATOMIC_COUNTER_BUFFER_SIZE" type="int64" count="1" indexed="GL_MAX_ATOMIC_COUNTER_BUFFER_BINDINGS" plain="no"/>
    <state name="GL_VERTEX_BINDING_BUFFER" type="name" count="1" indexed="GL_MAX_VERTEX_ATTRIB_BINDINGS" plain="no"/>
    <state name="GL_VERTEX_BINDING_OFFSET" type="int64" count="1" indexed="GL_MAX_VERTEX_ATTRIB_BINDINGS" plain="no"/>
    <state name="GL_VERTEX_BINDING_STRIDE" type="int" count="1" indexed="GL_MAX_VERTEX_ATTRIB_BINDINGS" plain="no"/>
    <state name="GL_VERTEX_BINDING_DIVISOR" type="int" count="1" indexed="GL_MAX_VERTEX_ATTRIB_BINDINGS" plain="no"/>
  </table>
  <table name="Programs">
    <state name="GL_CURRENT_PROGRAM" type="name" count="1"/>
    <state name="GL_PROGRAM_PIPELINE_BINDING" type="name" count="1"/>
  </table>
  <table name="Hints">
    <state name="GL_LINE_SMOOTH_HINT" type="enum" count="1"/>
    <state name="GL_POLYGON_SMOOTH_HINT" type="enum" count="1"/>
    <state name="GL_TEXTURE_COMPRESSION_HINT" type="enum" count="1"/>
    <state name="GL_FRAGMENT_SHADER_DERIVATIVE_HINT" type="enum" count="1"/>
  </table>
  <table name="Debug output">
    <state name="GL_DEBUG_OUTPUT" type="bool" count="1"/>
    <state name="GL_DEBUG_OUTPUT_SYNCHRONOUS" type="bool" count="1"/>
    <state name="GL_DEBUG_GROUP_STACK_DEPTH" type="int" count="1"/>
  </table>
  <table name="Implementation-dependent values">
    <state name="GL_MAJOR_VERSION" type="int" count="1"/>
    <state name="GL_MINOR_VERSION" type="int" count="1"/>
    <state name="GL_CONTEXT_FLAGS" type="bitmask" count="1"/>
    <state name="GL_CONTEXT_PROFILE_MASK" type="bitmask" count="1"/>
    <state name="GL_NUM_EXTENSIONS" type="int" count="1"/>
    <state name="GL_MAX_TEXTURE_SIZE" type="int" count="1"/>
    <state name="GL_MAX_3D_TEXTURE_SIZE" type="int" count="1"/>
    <state name="GL_MAX_CUBE_MAP_TEXTURE_SIZE" type="int" count="1"/>
    <state name="GL_MAX_ARRAY_TEXTURE_LAYERS" type="int" count="1"/>
    <state name="GL_MAX_RENDERBUFFER_SIZE" type="int" count="1"/>
    <state name="GL_MAX_VIEWPORT_DIMS" type="int" count="2"/>
    <state name="GL_MAX_VIEWPORTS" type="int" count="1"/>
    <state name="GL_ALIASED_LINE_WIDTH_RANGE" type="float" count="2"/>
    <state name="GL_SMOOTH_LINE_WIDTH_RANGE" type="float" count="2"/>
    <state name="GL_POINT_SIZE_RANGE" type="float" count="2"/>
    <state name="GL_MAX_ELEMENTS_INDICES" type="int" count="1"/>
    <state name="GL_MAX_ELEMENTS_VERTICES" type="int" count="1"/>
    <state name="GL_MAX_VERTEX_ATTRIBS" type="int" count="1"/>
    <state name="GL_MAX_TEXTURE_IMAGE_UNITS" type="int" count="1"/>
    <state name="GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS" type="int" count="1"/>
    <state name="GL_MAX_VERTEX_UNIFORM_COMPONENTS" type="int" count="1"/>
    <state name="GL_MAX_FRAGMENT_UNIFORM_COMPONENTS" type="int" count="1"/>
    <state name="GL_MAX_DRAW_BUFFERS" type="int" count="1"/>
    <state name="GL_MAX_COLOR_ATTACHMENTS" type="int" count="1"/>
    <state name="GL_MAX_SAMPLES" type="int" count="1"/>
    <state name="GL_MAX_UNIFORM_BUFFER_BINDINGS" type="int" count="1"/>
    <state name="GL_MAX_TRANSFORM_FEEDBACK_BUFFERS" type="int" count="1"/>
    <state name="GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS" type="int" count="1"/>
    <state name="GL_MAX_ATOMIC_COUNTER_BUFFER_BINDINGS" type="int" count="1"/>
    <state name="GL_MAX_UNIFORM_BLOCK_SIZE" type="int64" count="1"/>
    <state name="GL_MAX_TEXTURE_LOD_BIAS" type="float" count="1"/>
    <state name="GL_MAX_CLIP_DISTANCES" type="int" count="1"/>
    <state name="GL_SUBPIXEL_BITS" type="int" count="1"/>
    <state name="GL_SAMPLE_BUFFERS" type="int" count="1"/>
    <state name="GL_SAMPLES" type="int" count="1"/>
    <state name="GL_NUM_COMPRESSED_TEXTURE_FORMATS" type="int" count="1"/>
    <state name="GL_COMPRESSED_TEXTURE_FORMATS" type="enum" count="GL_NUM_COMPRESSED_TEXTURE_FORMATS"/>
    <state name="GL_NUM_SHADER_BINARY_FORMATS" type="int" count="1"/>
    <state name="GL_MAX_SERVER_WAIT_TIMEOUT" type="int64" count="1"/>
    <state name="GL_MAX_COLOR_TEXTURE_SAMPLES" type="int" count="1"/>
    <state name="GL_MAX_DEPTH_TEXTURE_SAMPLES" type="int" count="1"/>
    <state name="GL_MAX_INTEGER_SAMPLES" type="int" count="1"/>
    <state name="GL_MAX_SAMPLE_MASK_WORDS" type="int" count="1"/>
    <state name="GL_MAX_FRAMEBUFFER_WIDTH" type="int" count="1"/>
    <state name="GL_MAX_FRAMEBUFFER_HEIGHT" type="int" count="1"/>
    <state name="GL_MAX_FRAMEBUFFER_LAYERS" type="int" count="1"/>
    <state name="GL_MAX_FRAMEBUFFER_SAMPLES" type="int" count="1"/>
    <state name="GL_MAX_RECTANGLE_TEXTURE_SIZE" type="int" count="1"/>
    <state name="GL_MAX_TEXTURE_BUFFER_SIZE" type="int" count="1"/>
    <state name="GL_MAX_DUAL_SOURCE_DRAW_BUFFERS" type="int" count="1"/>
    <state name="GL_MIN_PROGRAM_TEXEL_OFFSET" type="int" count="1"/>
    <state name="GL_MAX_PROGRAM_TEXEL_OFFSET" type="int" count="1"/>
    <state name="GL_MAX_UNIFORM_LOCATIONS" type="int" count="1"/>
    <state name="GL_MAX_LABEL_LENGTH" type="int" count="1"/>
    <state name="GL_MAX_VERTEX_ATTRIB_BINDINGS" type="int" count="1"/>
    <state name="GL_MAX_VERTEX_ATTRIB_RELATIVE_OFFSET" type="int" count="1"/>
    <state name="GL_MAX_VERTEX_UNIFORM_VECTORS" type="int" count="1"/>
    <state name="GL_MAX_VERTEX_UNIFORM_BLOCKS" type="int" count="1"/>
    <state name="GL_MAX_VERTEX_OUTPUT_COMPONENTS" type="int" count="1"/>
    <state name="GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS" type="int" count="1"/>
    <state name="GL_MAX_VERTEX_ATOMIC_COUNTERS" type="int" count="1"/>
    <state name="GL_MAX_VERTEX_SHADER_STORAGE_BLOCKS" type="int" count="1"/>
    <state name="GL_MAX_TESS_CONTROL_UNIFORM_BLOCKS" type="int" count="1"/>
    <state name="GL_MAX_TESS_CONTROL_ATOMIC_COUNTERS" type="int" count="1"/>
    <state name="GL_MAX_TESS_CONTROL_SHADER_STORAGE_BLOCKS" type="int" count="1"/>
    <state name="GL_MAX_TESS_EVALUATION_UNIFORM_BLOCKS" type="int" count="1"/>
    <state name="GL_MAX_TESS_EVALUATION_ATOMIC_COUNTERS" type="int" count="1"/>
    <state name="GL_MAX_TESS_EVALUATION_SHADER_STORAGE_BLOCKS" type="int" count="1"/>
    <state name="GL_MAX_GEOMETRY_UNIFORM_COMPONENTS" type="int" count="1"/>
    <state name="GL_MAX_GEOMETRY_UNIFORM_BLOCKS" type="int" count="1"/>
    <state name="GL_MAX_GEOMETRY_INPUT_COMPONENTS" type="int" count="1"/>
    <state name="GL_MAX_GEOMETRY_OUTPUT_COMPONENTS" type="int" count="1"/>
    <state name="GL_MAX_GEOMETRY_TEXTURE_IMAGE_UNITS" type="int" count="1"/>
    <state name="GL_MAX_GEOMETRY_ATOMIC_COUNTERS" type="int" count="1"/>
    <state name="GL_MAX_GEOMETRY_SHADER_STORAGE_BLOCKS" type="int" count="1"/>
    <state name="GL_MAX_FRAGMENT_UNIFORM_VECTORS" type="int" count="1"/>
    <state name="GL_MAX_FRAGMENT_UNIFORM_BLOCKS" type="int" count="1"/>
    <state name="GL_MAX_FRAGMENT_INPUT_COMPONENTS" type="int" count="1"/>
    <state name="GL_MAX_FRAGMENT_ATOMIC_COUNTERS" type="int" count="1"/>
    <state name="GL_MAX_FRAGMENT_SHADER_STORAGE_BLOCKS" type="int" count="1"/>
    <state name="GL_MAX_COMPUTE_UNIFORM_COMPONENTS" type="int" count="1"/>
    <state name="GL_MAX_COMPUTE_UNIFORM_BLOCKS" type="int" count="1"/>
    <state name="GL_MAX_COMPUTE_TEXTURE_IMAGE_UNITS" type="int" count="1"/>
    <state name="GL_MAX_COMPUTE_ATOMIC_COUNTERS" type="int" count="1"/>
    <state name="GL_MAX_COMPUTE_ATOMIC_COUNTER_BUFFERS" type="int" count="1"/>
    <state name="GL_MAX_COMPUTE_SHADER_STORAGE_BLOCKS" type="int" count="1"/>
    <state name="GL_MAX_COMPUTE_WORK_GROUP_INVOCATIONS" type="int" count="1"/>
    <state name="GL_MAX_COMPUTE_WORK_GROUP_COUNT" type="int" count="1" indexed="3" plain="no"/>
    <state name="GL_MAX_COMPUTE_WORK_GROUP_SIZE" type="int" count="1" indexed="3" plain="no"/>
    <state name="GL_MAX_COMBINED_UNIFORM_BLOCKS" type="int" count="1"/>
    <state name="GL_MAX_COMBINED_ATOMIC_COUNTERS" type="int" count="1"/>
    <state name="GL_MAX_COMBINED_SHADER_STORAGE_BLOCKS" type="int" count="1"/>
    <state name="GL_MAX_VARYING_COMPONENTS" type="int" count="1"/>
    <state name="GL_MAX_VARYING_VECTORS" type="int" count="1"/>
    <state name="GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT" type="int" count="1"/>
    <state name="GL_SHADER_STORAGE_BUFFER_OFFSET_ALIGNMENT" type="int" count="1"/>
    <state name="GL_TEXTURE_BUFFER_OFFSET_ALIGNMENT" type="int" count="1"/>
    <state name="GL_MIN_MAP_BUFFER_ALIGNMENT" type="int" count="1"/>
    <state name="GL_VIEWPORT_SUBPIXEL_BITS" type="int" count="1"/>
    <state name="GL_NUM_PROGRAM_BINARY_FORMATS" type="int" count="1"/>
    <state name="GL_MAX_DEBUG_GROUP_STACK_DEPTH" type="int" count="1"/>
    <state name="GL_MAX_ELEMENT_INDEX" type="int64" count="1"/>
    <state name="GL_MAX_COMBINED_VERTEX_UNIFORM_COMPONENTS" type="int64" count="1"/>
    <state name="GL_MAX_COMBINED_TESS_CONTROL_UNIFORM_COMPONENTS" type="int64" count="1"/>
    <state name="GL_MAX_COMBINED_TESS_EVALUATION_UNIFORM_COMPONENTS" type="int64" count="1"/>
    <state name="GL_MAX_COMBINED_GEOMETRY_UNIFORM_COMPONENTS" type="int64" count="1"/>
    <state name="GL_MAX_COMBINED_FRAGMENT_UNIFORM_COMPONENTS" type="int64" count="1"/>
    <state name="GL_MAX_COMBINED_COMPUTE_UNIFORM_COMPONENTS" type="int64" count="1"/>
    <state name="GL_POINT_SIZE_GRANULARITY" type="float" count="1"/>
    <state name="GL_SMOOTH_LINE_WIDTH_GRANULARITY" type="float" count="1"/>
    <state name="GL_VIEWPORT_BOUNDS_RANGE" type="float" count="2"/>
    <state name="GL_LAYER_PROVOKING_VERTEX" type="enum" count="1"/>
    <state name="GL_VIEWPORT_INDEX_PROVOKING_VERTEX" type="enum" count="1"/>
    <state name="GL_IMPLEMENTATION_COLOR_READ_FORMAT" type="enum" count="1"/>
    <state name="GL_IMPLEMENTATION_COLOR_READ_TYPE" type="enum" count="1"/>
    <state name="GL_DOUBLEBUFFER" type="bool" count="1"/>
    <state name="GL_STEREO" type="bool" count="1"/>
    <state name="GL_SHADER_COMPILER" type="bool" count="1"/>
    <state name="GL_PROGRAM_BINARY_FORMATS" type="enum" count="GL_NUM_PROGRAM_BINARY_FORMATS"/>
    <state name="GL_SHADER_BINARY_FORMATS" type="enum" count="GL_NUM_SHADER_BINARY_FORMATS"/>
  </table>
  <table name="Compatibility profile only (an error in a core context)">
    <state name="GL_CURRENT_COLOR" type="float" count="4"/>
    <state name="GL_MATRIX_MODE" type="enum" count="1"/>
    <state name="GL_MODELVIEW_MATRIX" type="float" count="16"/>
    <state name="GL_PROJECTION_MATRIX" type="float" count="16"/>
    <state name="GL_SHADE_MODEL" type="enum" count="1"/>
    <state name="GL_LIGHTING" type="bool" count="1"/>
    <state name="GL_TEXTURE_2D" type="bool" count="1"/>
    <state name="GL_FOG" type="bool" count="1"/>
    <state name="GL_ALPHA_TEST" type="bool" count="1"/>
  </table>
</states>
