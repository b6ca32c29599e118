<?xml version="1.0" encoding="UTF-8"?>
<!-- The units of GLEW 2.2 that gl.xml and glx.xml lack, in their schema. Names, token
     values and prototypes are GLEW 2.2's (GL/glew.h and GL/glxew.h); what the Khronos
     files define is referred to, not defined again. See registry/README.md. -->
<registry>
  <types>
    <type api="gl">typedef void (<apientry/> *<name>GLLOGPROCREGAL</name>)(GLenum stream, GLsizei length, const GLchar *message, void *context);</type>
  </types>
  <enums namespace="GL" vendor="GLEW" comment="tokens of GLEW 2.2 units the Khronos XML lacks">
    <enum value="0x91CE" name="GL_FLOAT16_SAMPLER_1D_AMD"/>
    <enum value="0x91CF" name="GL_FLOAT16_SAMPLER_2D_AMD"/>
    <enum value="0x91D0" name="GL_FLOAT16_SAMPLER_3D_AMD"/>
    <enum value="0x91D1" name="GL_FLOAT16_SAMPLER_CUBE_AMD"/>
    <enum value="0x91D2" name="GL_FLOAT16_SAMPLER_2D_RECT_AMD"/>
    <enum value="0x91D3" name="GL_FLOAT16_SAMPLER_1D_ARRAY_AMD"/>
    <enum value="0x91D4" name="GL_FLOAT16_SAMPLER_2D_ARRAY_AMD"/>
    <enum value="0x91D5" name="GL_FLOAT16_SAMPLER_CUBE_MAP_ARRAY_AMD"/>
    <enum value="0x91D6" name="GL_FLOAT16_SAMPLER_BUFFER_AMD"/>
    <enum value="0x91D7" name="GL_FLOAT16_SAMPLER_2D_MULTISAMPLE_AMD"/>
    <enum value="0x91D8" name="GL_FLOAT16_SAMPLER_2D_MULTISAMPLE_ARRAY_AMD"/>
    <enum value="0x91D9" name="GL_FLOAT16_SAMPLER_1D_SHADOW_AMD"/>
    <enum value="0x91DA" name="GL_FLOAT16_SAMPLER_2D_SHADOW_AMD"/>
    <enum value="0x91DB" name="GL_FLOAT16_SAMPLER_2D_RECT_SHADOW_AMD"/>
    <enum value="0x91DC" name="GL_FLOAT16_SAMPLER_1D_ARRAY_SHADOW_AMD"/>
    <enum value="0x91DD" name="GL_FLOAT16_SAMPLER_2D_ARRAY_SHADOW_AMD"/>
    <enum value="0x91DE" name="GL_FLOAT16_SAMPLER_CUBE_SHADOW_AMD"/>
    <enum value="0x91DF" name="GL_FLOAT16_SAMPLER_CUBE_MAP_ARRAY_SHADOW_AMD"/>
    <enum value="0x91E0" name="GL_FLOAT16_IMAGE_1D_AMD"/>
    <enum value="0x91E1" name="GL_FLOAT16_IMAGE_2D_AMD"/>
    <enum value="0x91E2" name="GL_FLOAT16_IMAGE_3D_AMD"/>
    <enum value="0x91E3" name="GL_FLOAT16_IMAGE_2D_RECT_AMD"/>
    <enum value="0x91E4" name="GL_FLOAT16_IMAGE_CUBE_AMD"/>
    <enum value="0x91E5" name="GL_FLOAT16_IMAGE_1D_ARRAY_AMD"/>
    <enum value="0x91E6" name="GL_FLOAT16_IMAGE_2D_ARRAY_AMD"/>
    <enum value="0x91E7" name="GL_FLOAT16_IMAGE_CUBE_MAP_ARRAY_AMD"/>
    <enum value="0x91E8" name="GL_FLOAT16_IMAGE_BUFFER_AMD"/>
    <enum value="0x91E9" name="GL_FLOAT16_IMAGE_2D_MULTISAMPLE_AMD"/>
    <enum value="0x91EA" name="GL_FLOAT16_IMAGE_2D_MULTISAMPLE_ARRAY_AMD"/>
    <enum value="0x83F0" name="GL_COMPRESSED_RGB_S3TC_DXT1_ANGLE"/>
    <enum value="0x83F1" name="GL_COMPRESSED_RGBA_S3TC_DXT1_ANGLE"/>
    <enum value="0x8864" name="GL_QUERY_COUNTER_BITS_ANGLE"/>
    <enum value="0x8865" name="GL_CURRENT_QUERY_ANGLE"/>
    <enum value="0x8866" name="GL_QUERY_RESULT_ANGLE"/>
    <enum value="0x8867" name="GL_QUERY_RESULT_AVAILABLE_ANGLE"/>
    <enum value="0x88BF" name="GL_TIME_ELAPSED_ANGLE"/>
    <enum value="0x8E28" name="GL_TIMESTAMP_ANGLE"/>
    <enum value="0x8A10" name="GL_MIN_PBUFFER_VIEWPORT_DIMS_APPLE"/>
    <enum value="0x60B0" name="GL_TEXTURE_POINT_MODE_ATIX"/>
    <enum value="0x60B1" name="GL_TEXTURE_POINT_ONE_COORD_ATIX"/>
    <enum value="0x60B2" name="GL_TEXTURE_POINT_SPRITE_ATIX"/>
    <enum value="0x60B3" name="GL_POINT_SPRITE_CULL_MODE_ATIX"/>
    <enum value="0x60B4" name="GL_POINT_SPRITE_CULL_CENTER_ATIX"/>
    <enum value="0x60B5" name="GL_POINT_SPRITE_CULL_CLIP_ATIX"/>
    <enum value="0x8744" name="GL_MODULATE_ADD_ATIX"/>
    <enum value="0x8745" name="GL_MODULATE_SIGNED_ADD_ATIX"/>
    <enum value="0x8746" name="GL_MODULATE_SUBTRACT_ATIX"/>
    <enum value="0x8747" name="GL_SECONDARY_COLOR_ATIX"/>
    <enum value="0x8748" name="GL_TEXTURE_OUTPUT_RGB_ATIX"/>
    <enum value="0x8749" name="GL_TEXTURE_OUTPUT_ALPHA_ATIX"/>
    <enum value="0x610E" name="GL_OUTPUT_POINT_SIZE_ATIX"/>
    <enum value="0x890E" name="GL_CG_VERTEX_SHADER_EXT"/>
    <enum value="0x890F" name="GL_CG_FRAGMENT_SHADER_EXT"/>
    <enum value="0x8400" name="GL_FRAGMENT_LIGHTING_EXT"/>
    <enum value="0x8401" name="GL_FRAGMENT_COLOR_MATERIAL_EXT"/>
    <enum value="0x8402" name="GL_FRAGMENT_COLOR_MATERIAL_FACE_EXT"/>
    <enum value="0x8403" name="GL_FRAGMENT_COLOR_MATERIAL_PARAMETER_EXT"/>
    <enum value="0x8404" name="GL_MAX_FRAGMENT_LIGHTS_EXT"/>
    <enum value="0x8405" name="GL_MAX_ACTIVE_LIGHTS_EXT"/>
    <enum value="0x8406" name="GL_CURRENT_RASTER_NORMAL_EXT"/>
    <enum value="0x8407" name="GL_LIGHT_ENV_MODE_EXT"/>
    <enum value="0x8408" name="GL_FRAGMENT_LIGHT_MODEL_LOCAL_VIEWER_EXT"/>
    <enum value="0x8409" name="GL_FRAGMENT_LIGHT_MODEL_TWO_SIDE_EXT"/>
    <enum value="0x840A" name="GL_FRAGMENT_LIGHT_MODEL_AMBIENT_EXT"/>
    <enum value="0x840B" name="GL_FRAGMENT_LIGHT_MODEL_NORMAL_INTERPOLATION_EXT"/>
    <enum value="0x840C" name="GL_FRAGMENT_LIGHT0_EXT"/>
    <enum value="0x8413" name="GL_FRAGMENT_LIGHT7_EXT"/>
    <enum value="0x812F" name="GL_CLAMP_TO_EDGE_EXT"/>
    <enum value="0x84F5" name="GL_TEXTURE_RECTANGLE_EXT"/>
    <enum value="0x84F6" name="GL_TEXTURE_BINDING_RECTANGLE_EXT"/>
    <enum value="0x84F7" name="GL_PROXY_TEXTURE_RECTANGLE_EXT"/>
    <enum value="0x84F8" name="GL_MAX_RECTANGLE_TEXTURE_SIZE_EXT"/>
    <enum value="0x0" name="GL_KTX_FRONT_REGION"/>
    <enum value="0x1" name="GL_KTX_BACK_REGION"/>
    <enum value="0x2" name="GL_KTX_Z_REGION"/>
    <enum value="0x3" name="GL_KTX_STENCIL_REGION"/>
    <enum value="0x90F4" name="GL_3DVISION_STEREO_NV"/>
    <enum value="0x90F5" name="GL_STEREO_SEPARATION_NV"/>
    <enum value="0x90F6" name="GL_STEREO_CONVERGENCE_NV"/>
    <enum value="0x90F7" name="GL_STEREO_CUTOFF_NV"/>
    <enum value="0x90F8" name="GL_STEREO_PROJECTION_NV"/>
    <enum value="0x90F9" name="GL_STEREO_PROJECTION_PERSPECTIVE_NV"/>
    <enum value="0x90FA" name="GL_STEREO_PROJECTION_ORTHO_NV"/>
    <enum value="0x80E0" name="GL_BGR_NV"/>
    <enum value="0x8864" name="GL_SAMPLE_COUNT_BITS_NV"/>
    <enum value="0x8865" name="GL_CURRENT_SAMPLE_COUNT_QUERY_NV"/>
    <enum value="0x8866" name="GL_QUERY_RESULT_NV"/>
    <enum value="0x8867" name="GL_QUERY_RESULT_AVAILABLE_NV"/>
    <enum value="0x8914" name="GL_SAMPLE_COUNT_NV"/>
    <enum value="0x0D02" name="GL_PACK_ROW_LENGTH_NV"/>
    <enum value="0x0D03" name="GL_PACK_SKIP_ROWS_NV"/>
    <enum value="0x0D04" name="GL_PACK_SKIP_PIXELS_NV"/>
    <enum value="0x8C3A" name="GL_R11F_G11F_B10F_NV"/>
    <enum value="0x8C3B" name="GL_UNSIGNED_INT_10F_11F_11F_REV_NV"/>
    <enum value="0x890B" name="GL_NVIDIA_PLATFORM_BINARY_NV"/>
    <enum value="0x806D" name="GL_UNPACK_SKIP_IMAGES_NV"/>
    <enum value="0x806E" name="GL_UNPACK_IMAGE_HEIGHT_NV"/>
    <enum value="0x88FF" name="GL_MAX_ARRAY_TEXTURE_LAYERS_NV"/>
    <enum value="0x8C1A" name="GL_TEXTURE_2D_ARRAY_NV"/>
    <enum value="0x8C1D" name="GL_TEXTURE_BINDING_2D_ARRAY_NV"/>
    <enum value="0x8CD4" name="GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER_NV"/>
    <enum value="0x8DC1" name="GL_SAMPLER_2D_ARRAY_NV"/>
    <enum value="0x8C70" name="GL_COMPRESSED_LUMINANCE_LATC1_NV"/>
    <enum value="0x8C71" name="GL_COMPRESSED_SIGNED_LUMINANCE_LATC1_NV"/>
    <enum value="0x8C72" name="GL_COMPRESSED_LUMINANCE_ALPHA_LATC2_NV"/>
    <enum value="0x8C73" name="GL_COMPRESSED_SIGNED_LUMINANCE_ALPHA_LATC2_NV"/>
    <enum value="0x83F0" name="GL_COMPRESSED_RGB_S3TC_DXT1_NV"/>
    <enum value="0x83F1" name="GL_COMPRESSED_RGBA_S3TC_DXT1_NV"/>
    <enum value="0x83F2" name="GL_COMPRESSED_RGBA_S3TC_DXT3_NV"/>
    <enum value="0x83F3" name="GL_COMPRESSED_RGBA_S3TC_DXT5_NV"/>
    <enum value="0x9322" name="GL_ERROR_REGAL"/>
    <enum value="0x9323" name="GL_DEBUG_REGAL"/>
    <enum value="0x9324" name="GL_LOG_REGAL"/>
    <enum value="0x9325" name="GL_EMULATION_REGAL"/>
    <enum value="0x9326" name="GL_DRIVER_REGAL"/>
    <enum value="0x9360" name="GL_MISSING_REGAL"/>
    <enum value="0x9361" name="GL_TRACE_REGAL"/>
    <enum value="0x9362" name="GL_CACHE_REGAL"/>
    <enum value="0x9363" name="GL_CODE_REGAL"/>
    <enum value="0x9364" name="GL_STATISTICS_REGAL"/>
    <enum value="0x9319" name="GL_LOG_ERROR_REGAL"/>
    <enum value="0x931A" name="GL_LOG_WARNING_REGAL"/>
    <enum value="0x931B" name="GL_LOG_INFO_REGAL"/>
    <enum value="0x931C" name="GL_LOG_APP_REGAL"/>
    <enum value="0x931D" name="GL_LOG_DRIVER_REGAL"/>
    <enum value="0x931E" name="GL_LOG_INTERNAL_REGAL"/>
    <enum value="0x931F" name="GL_LOG_DEBUG_REGAL"/>
    <enum value="0x9320" name="GL_LOG_STATUS_REGAL"/>
    <enum value="0x9321" name="GL_LOG_HTTP_REGAL"/>
    <enum value="0x85A5" name="GL_EXTENDED_RANGE_SGIS"/>
    <enum value="0x85A6" name="GL_MIN_RED_SGIS"/>
    <enum value="0x85A7" name="GL_MAX_RED_SGIS"/>
    <enum value="0x85A8" name="GL_MIN_GREEN_SGIS"/>
    <enum value="0x85A9" name="GL_MAX_GREEN_SGIS"/>
    <enum value="0x85AA" name="GL_MIN_BLUE_SGIS"/>
    <enum value="0x85AB" name="GL_MAX_BLUE_SGIS"/>
    <enum value="0x85AC" name="GL_MIN_ALPHA_SGIS"/>
    <enum value="0x85AD" name="GL_MAX_ALPHA_SGIS"/>
    <enum value="0x83C0" name="GL_SELECTED_TEXTURE_SGIS"/>
    <enum value="0x83C1" name="GL_SELECTED_TEXTURE_COORD_SET_SGIS"/>
    <enum value="0x83C2" name="GL_SELECTED_TEXTURE_TRANSFORM_SGIS"/>
    <enum value="0x83C3" name="GL_MAX_TEXTURES_SGIS"/>
    <enum value="0x83C4" name="GL_MAX_TEXTURE_COORD_SETS_SGIS"/>
    <enum value="0x83C5" name="GL_TEXTURE_COORD_SET_INTERLEAVE_FACTOR_SGIS"/>
    <enum value="0x83C6" name="GL_TEXTURE_ENV_COORD_SET_SGIS"/>
    <enum value="0x83C7" name="GL_TEXTURE0_SGIS"/>
    <enum value="0x83C8" name="GL_TEXTURE1_SGIS"/>
    <enum value="0x83C9" name="GL_TEXTURE2_SGIS"/>
    <enum value="0x83CA" name="GL_TEXTURE3_SGIS"/>
    <enum value="0x6080" name="GL_BALI_NUM_TRIS_CULLED_INSTRUMENT"/>
    <enum value="0x6081" name="GL_BALI_NUM_PRIMS_CLIPPED_INSTRUMENT"/>
    <enum value="0x6082" name="GL_BALI_NUM_PRIMS_REJECT_INSTRUMENT"/>
    <enum value="0x6083" name="GL_BALI_NUM_PRIMS_CLIP_RESULT_INSTRUMENT"/>
    <enum value="0x6090" name="GL_BALI_FRAGMENTS_GENERATED_INSTRUMENT"/>
    <enum value="0x6091" name="GL_BALI_DEPTH_PASS_INSTRUMENT"/>
    <enum value="0x6092" name="GL_BALI_R_CHIP_COUNT"/>
    <enum value="0x601C" name="GL_FUNC_COMPLEX_ADD_EXT"/>
    <enum value="0x601B" name="GL_FUNC_COMPLEX_MULTIPLY_EXT"/>
    <enum value="0x8317" name="GL_COLOR_MATRIX_HINT"/>
    <enum value="0x8340" name="GL_ENV_MAP_SGIX"/>
    <enum value="0x8341" name="GL_CUBE_MAP_SGIX"/>
    <enum value="0x8342" name="GL_CUBE_MAP_ZP_SGIX"/>
    <enum value="0x8343" name="GL_CUBE_MAP_ZN_SGIX"/>
    <enum value="0x8344" name="GL_CUBE_MAP_XN_SGIX"/>
    <enum value="0x8345" name="GL_CUBE_MAP_XP_SGIX"/>
    <enum value="0x8346" name="GL_CUBE_MAP_YN_SGIX"/>
    <enum value="0x8347" name="GL_CUBE_MAP_YP_SGIX"/>
    <enum value="0x8348" name="GL_CUBE_MAP_BINDING_SGIX"/>
    <enum value="0x1" name="GL_GEOMETRY_BIT"/>
    <enum value="0x2" name="GL_IMAGE_BIT"/>
    <enum value="0x81FE" name="GL_FOG_BLEND_ALPHA_SGIX"/>
    <enum value="0x81FF" name="GL_FOG_BLEND_COLOR_SGIX"/>
    <enum value="0x8323" name="GL_FOG_TYPE_SGIX"/>
    <enum value="0x8324" name="GL_UNIFORM_SGIX"/>
    <enum value="0x8325" name="GL_LAYERED_SGIX"/>
    <enum value="0x8326" name="GL_FOG_GROUND_PLANE_SGIX"/>
    <enum value="0x8327" name="GL_FOG_LAYERS_POINTS_SGIX"/>
    <enum value="0x8328" name="GL_MAX_FOG_LAYERS_POINTS_SGIX"/>
    <enum value="0x81FC" name="GL_FOG_SCALE_SGIX"/>
    <enum value="0x81FD" name="GL_FOG_SCALE_VALUE_SGIX"/>
    <enum value="0x8436" name="GL_EYE_SPACE_SGIX"/>
    <enum value="0x8437" name="GL_TANGENT_SPACE_SGIX"/>
    <enum value="0x8438" name="GL_OBJECT_SPACE_SGIX"/>
    <enum value="0x843D" name="GL_FRAGMENT_LIGHT_SPACE_SGIX"/>
    <enum value="0x8460" name="GL_RGB_ICC_SGIX"/>
    <enum value="0x8461" name="GL_RGBA_ICC_SGIX"/>
    <enum value="0x8462" name="GL_ALPHA_ICC_SGIX"/>
    <enum value="0x8463" name="GL_LUMINANCE_ICC_SGIX"/>
    <enum value="0x8464" name="GL_INTENSITY_ICC_SGIX"/>
    <enum value="0x8465" name="GL_LUMINANCE_ALPHA_ICC_SGIX"/>
    <enum value="0x8466" name="GL_R5_G6_B5_ICC_SGIX"/>
    <enum value="0x8467" name="GL_R5_G6_B5_A8_ICC_SGIX"/>
    <enum value="0x8468" name="GL_ALPHA16_ICC_SGIX"/>
    <enum value="0x8469" name="GL_LUMINANCE16_ICC_SGIX"/>
    <enum value="0x846A" name="GL_INTENSITY16_ICC_SGIX"/>
    <enum value="0x846B" name="GL_LUMINANCE16_ALPHA8_ICC_SGIX"/>
    <enum value="0x81CB" name="GL_MAP1_VERTEX_3_NURBS_SGIX"/>
    <enum value="0x81CC" name="GL_MAP1_VERTEX_4_NURBS_SGIX"/>
    <enum value="0x81CD" name="GL_MAP1_INDEX_NURBS_SGIX"/>
    <enum value="0x81CE" name="GL_MAP1_COLOR_4_NURBS_SGIX"/>
    <enum value="0x81CF" name="GL_MAP1_NORMAL_NURBS_SGIX"/>
    <enum value="0x81E0" name="GL_MAP1_TEXTURE_COORD_1_NURBS_SGIX"/>
    <enum value="0x81E1" name="GL_MAP1_TEXTURE_COORD_2_NURBS_SGIX"/>
    <enum value="0x81E2" name="GL_MAP1_TEXTURE_COORD_3_NURBS_SGIX"/>
    <enum value="0x81E3" name="GL_MAP1_TEXTURE_COORD_4_NURBS_SGIX"/>
    <enum value="0x81E4" name="GL_MAP2_VERTEX_3_NURBS_SGIX"/>
    <enum value="0x81E5" name="GL_MAP2_VERTEX_4_NURBS_SGIX"/>
    <enum value="0x81E6" name="GL_MAP2_INDEX_NURBS_SGIX"/>
    <enum value="0x81E7" name="GL_MAP2_COLOR_4_NURBS_SGIX"/>
    <enum value="0x81E8" name="GL_MAP2_NORMAL_NURBS_SGIX"/>
    <enum value="0x81E9" name="GL_MAP2_TEXTURE_COORD_1_NURBS_SGIX"/>
    <enum value="0x81EA" name="GL_MAP2_TEXTURE_COORD_2_NURBS_SGIX"/>
    <enum value="0x81EB" name="GL_MAP2_TEXTURE_COORD_3_NURBS_SGIX"/>
    <enum value="0x81EC" name="GL_MAP2_TEXTURE_COORD_4_NURBS_SGIX"/>
    <enum value="0x81ED" name="GL_NURBS_KNOT_COUNT_SGIX"/>
    <enum value="0x81EE" name="GL_NURBS_KNOT_VECTOR_SGIX"/>
    <enum value="0x6060" name="GL_OCCLUSION_INSTRUMENT_SGIX"/>
    <enum value="0x8193" name="GL_SPOT_CUTOFF_DELTA_SGIX"/>
    <enum value="0x832E" name="GL_TEXTURE_MIPMAP_ANISOTROPY_SGIX"/>
    <enum value="0x832F" name="GL_MAX_MIPMAP_ANISOTROPY_SGIX"/>
    <enum value="0x832A" name="GL_PHASE_SGIX"/>
    <enum value="0x85E0" name="GL_RGB_SIGNED_SGIX"/>
    <enum value="0x85E1" name="GL_RGBA_SIGNED_SGIX"/>
    <enum value="0x85E2" name="GL_ALPHA_SIGNED_SGIX"/>
    <enum value="0x85E3" name="GL_LUMINANCE_SIGNED_SGIX"/>
    <enum value="0x85E4" name="GL_INTENSITY_SIGNED_SGIX"/>
    <enum value="0x85E5" name="GL_LUMINANCE_ALPHA_SIGNED_SGIX"/>
    <enum value="0x85E6" name="GL_RGB16_SIGNED_SGIX"/>
    <enum value="0x85E7" name="GL_RGBA16_SIGNED_SGIX"/>
    <enum value="0x85E8" name="GL_ALPHA16_SIGNED_SGIX"/>
    <enum value="0x85E9" name="GL_LUMINANCE16_SIGNED_SGIX"/>
    <enum value="0x85EA" name="GL_INTENSITY16_SIGNED_SGIX"/>
    <enum value="0x85EB" name="GL_LUMINANCE16_ALPHA16_SIGNED_SGIX"/>
    <enum value="0x85EC" name="GL_RGB_EXTENDED_RANGE_SGIX"/>
    <enum value="0x85ED" name="GL_RGBA_EXTENDED_RANGE_SGIX"/>
    <enum value="0x85EE" name="GL_ALPHA_EXTENDED_RANGE_SGIX"/>
    <enum value="0x85EF" name="GL_LUMINANCE_EXTENDED_RANGE_SGIX"/>
    <enum value="0x85F0" name="GL_INTENSITY_EXTENDED_RANGE_SGIX"/>
    <enum value="0x85F1" name="GL_LUMINANCE_ALPHA_EXTENDED_RANGE_SGIX"/>
    <enum value="0x85F2" name="GL_RGB16_EXTENDED_RANGE_SGIX"/>
    <enum value="0x85F3" name="GL_RGBA16_EXTENDED_RANGE_SGIX"/>
    <enum value="0x85F4" name="GL_ALPHA16_EXTENDED_RANGE_SGIX"/>
    <enum value="0x85F5" name="GL_LUMINANCE16_EXTENDED_RANGE_SGIX"/>
    <enum value="0x85F6" name="GL_INTENSITY16_EXTENDED_RANGE_SGIX"/>
    <enum value="0x85F7" name="GL_LUMINANCE16_ALPHA16_EXTENDED_RANGE_SGIX"/>
    <enum value="0x85F8" name="GL_MIN_LUMINANCE_SGIS"/>
    <enum value="0x85F9" name="GL_MAX_LUMINANCE_SGIS"/>
    <enum value="0x85FA" name="GL_MIN_INTENSITY_SGIS"/>
    <enum value="0x85FB" name="GL_MAX_INTENSITY_SGIS"/>
    <enum value="0x81BD" name="GL_COMPLEX_UNSIGNED_BYTE_SGI"/>
    <enum value="0x81BE" name="GL_COMPLEX_BYTE_SGI"/>
    <enum value="0x81BF" name="GL_COMPLEX_UNSIGNED_SHORT_SGI"/>
    <enum value="0x81C0" name="GL_COMPLEX_SHORT_SGI"/>
    <enum value="0x81C1" name="GL_COMPLEX_UNSIGNED_INT_SGI"/>
    <enum value="0x81C2" name="GL_COMPLEX_INT_SGI"/>
    <enum value="0x81C3" name="GL_COMPLEX_FLOAT_SGI"/>
    <enum value="0x81C4" name="GL_PIXEL_TRANSFORM_OPERATOR_SGI"/>
    <enum value="0x81C5" name="GL_CONVOLUTION_SGI"/>
    <enum value="0x81C6" name="GL_FFT_1D_SGI"/>
    <enum value="0x81C7" name="GL_PIXEL_TRANSFORM_SGI"/>
    <enum value="0x81C8" name="GL_MAX_FFT_WIDTH_SGI"/>
    <enum value="0x00000100" name="GLX_RGBA_FLOAT_ATI_BIT"/>
    <enum value="0x9800" name="GLX_BIND_TO_TEXTURE_RGB_ATI"/>
    <enum value="0x9801" name="GLX_BIND_TO_TEXTURE_RGBA_ATI"/>
    <enum value="0x9802" name="GLX_TEXTURE_FORMAT_ATI"/>
    <enum value="0x9803" name="GLX_TEXTURE_TARGET_ATI"/>
    <enum value="0x9804" name="GLX_MIPMAP_TEXTURE_ATI"/>
    <enum value="0x9805" name="GLX_TEXTURE_RGB_ATI"/>
    <enum value="0x9806" name="GLX_TEXTURE_RGBA_ATI"/>
    <enum value="0x9807" name="GLX_NO_TEXTURE_ATI"/>
    <enum value="0x9808" name="GLX_TEXTURE_CUBE_MAP_ATI"/>
    <enum value="0x9809" name="GLX_TEXTURE_1D_ATI"/>
    <enum value="0x980A" name="GLX_TEXTURE_2D_ATI"/>
    <enum value="0x980B" name="GLX_MIPMAP_LEVEL_ATI"/>
    <enum value="0x980C" name="GLX_CUBE_MAP_FACE_ATI"/>
    <enum value="0x980D" name="GLX_TEXTURE_CUBE_MAP_POSITIVE_X_ATI"/>
    <enum value="0x980E" name="GLX_TEXTURE_CUBE_MAP_NEGATIVE_X_ATI"/>
    <enum value="0x980F" name="GLX_TEXTURE_CUBE_MAP_POSITIVE_Y_ATI"/>
    <enum value="0x9810" name="GLX_TEXTURE_CUBE_MAP_NEGATIVE_Y_ATI"/>
    <enum value="0x9811" name="GLX_TEXTURE_CUBE_MAP_POSITIVE_Z_ATI"/>
    <enum value="0x9812" name="GLX_TEXTURE_CUBE_MAP_NEGATIVE_Z_ATI"/>
    <enum value="0x9813" name="GLX_FRONT_LEFT_ATI"/>
    <enum value="0x9814" name="GLX_FRONT_RIGHT_ATI"/>
    <enum value="0x9815" name="GLX_BACK_LEFT_ATI"/>
    <enum value="0x9816" name="GLX_BACK_RIGHT_ATI"/>
    <enum value="0x9817" name="GLX_AUX0_ATI"/>
    <enum value="0x9818" name="GLX_AUX1_ATI"/>
    <enum value="0x9819" name="GLX_AUX2_ATI"/>
    <enum value="0x981A" name="GLX_AUX3_ATI"/>
    <enum value="0x981B" name="GLX_AUX4_ATI"/>
    <enum value="0x981C" name="GLX_AUX5_ATI"/>
    <enum value="0x981D" name="GLX_AUX6_ATI"/>
    <enum value="0x981E" name="GLX_AUX7_ATI"/>
    <enum value="0x981F" name="GLX_AUX8_ATI"/>
    <enum value="0x9820" name="GLX_AUX9_ATI"/>
    <enum value="0x9821" name="GLX_BIND_TO_TEXTURE_LUMINANCE_ATI"/>
    <enum value="0x9822" name="GLX_BIND_TO_TEXTURE_INTENSITY_ATI"/>
    <enum value="0x8171" name="GLX_VIDEO_RESIZE_SUN"/>
    <enum value="0x85CD" name="GL_VIDEO_RESIZE_COMPENSATION_SUN"/>
  </enums>
  <commands namespace="GL">
    <command>
      <proto>void <name>glBeginQueryANGLE</name></proto>
      <param><ptype>GLenum</ptype> <name>target</name></param>
      <param><ptype>GLuint</ptype> <name>id</name></param>
    </command>
    <command>
      <proto>void <name>glDeleteQueriesANGLE</name></proto>
      <param><ptype>GLsizei</ptype> <name>n</name></param>
      <param>const <ptype>GLuint</ptype> *<name>ids</name></param>
    </command>
    <command>
      <proto>void <name>glEndQueryANGLE</name></proto>
      <param><ptype>GLenum</ptype> <name>target</name></param>
    </command>
    <command>
      <proto>void <name>glGenQueriesANGLE</name></proto>
      <param><ptype>GLsizei</ptype> <name>n</name></param>
      <param><ptype>GLuint</ptype> *<name>ids</name></param>
    </command>
    <command>
      <proto>void <name>glGetQueryObjecti64vANGLE</name></proto>
      <param><ptype>GLuint</ptype> <name>id</name></param>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param><ptype>GLint64</ptype> *<name>params</name></param>
    </command>
    <command>
      <proto>void <name>glGetQueryObjectivANGLE</name></proto>
      <param><ptype>GLuint</ptype> <name>id</name></param>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param><ptype>GLint</ptype> *<name>params</name></param>
    </command>
    <command>
      <proto>void <name>glGetQueryObjectui64vANGLE</name></proto>
      <param><ptype>GLuint</ptype> <name>id</name></param>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param><ptype>GLuint64</ptype> *<name>params</name></param>
    </command>
    <command>
      <proto>void <name>glGetQueryObjectuivANGLE</name></proto>
      <param><ptype>GLuint</ptype> <name>id</name></param>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param><ptype>GLuint</ptype> *<name>params</name></param>
    </command>
    <command>
      <proto>void <name>glGetQueryivANGLE</name></proto>
      <param><ptype>GLenum</ptype> <name>target</name></param>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param><ptype>GLint</ptype> *<name>params</name></param>
    </command>
    <command>
      <proto><ptype>GLboolean</ptype> <name>glIsQueryANGLE</name></proto>
      <param><ptype>GLuint</ptype> <name>id</name></param>
    </command>
    <command>
      <proto>void <name>glQueryCounterANGLE</name></proto>
      <param><ptype>GLuint</ptype> <name>id</name></param>
      <param><ptype>GLenum</ptype> <name>target</name></param>
    </command>
    <command>
      <proto>void <name>glFragmentColorMaterialEXT</name></proto>
      <param><ptype>GLenum</ptype> <name>face</name></param>
      <param><ptype>GLenum</ptype> <name>mode</name></param>
    </command>
    <command>
      <proto>void <name>glFragmentLightModelfEXT</name></proto>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param><ptype>GLfloat</ptype> <name>param</name></param>
    </command>
    <command>
      <proto>void <name>glFragmentLightModelfvEXT</name></proto>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param><ptype>GLfloat</ptype> *<name>params</name></param>
    </command>
    <command>
      <proto>void <name>glFragmentLightModeliEXT</name></proto>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param><ptype>GLint</ptype> <name>param</name></param>
    </command>
    <command>
      <proto>void <name>glFragmentLightModelivEXT</name></proto>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param><ptype>GLint</ptype> *<name>params</name></param>
    </command>
    <command>
      <proto>void <name>glFragmentLightfEXT</name></proto>
      <param><ptype>GLenum</ptype> <name>light</name></param>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param><ptype>GLfloat</ptype> <name>param</name></param>
    </command>
    <command>
      <proto>void <name>glFragmentLightfvEXT</name></proto>
      <param><ptype>GLenum</ptype> <name>light</name></param>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param><ptype>GLfloat</ptype> *<name>params</name></param>
    </command>
    <command>
      <proto>void <name>glFragmentLightiEXT</name></proto>
      <param><ptype>GLenum</ptype> <name>light</name></param>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param><ptype>GLint</ptype> <name>param</name></param>
    </command>
    <command>
      <proto>void <name>glFragmentLightivEXT</name></proto>
      <param><ptype>GLenum</ptype> <name>light</name></param>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param><ptype>GLint</ptype> *<name>params</name></param>
    </command>
    <command>
      <proto>void <name>glFragmentMaterialfEXT</name></proto>
      <param><ptype>GLenum</ptype> <name>face</name></param>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param>const <ptype>GLfloat</ptype> <name>param</name></param>
    </command>
    <command>
      <proto>void <name>glFragmentMaterialfvEXT</name></proto>
      <param><ptype>GLenum</ptype> <name>face</name></param>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param>const <ptype>GLfloat</ptype> *<name>params</name></param>
    </command>
    <command>
      <proto>void <name>glFragmentMaterialiEXT</name></proto>
      <param><ptype>GLenum</ptype> <name>face</name></param>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param>const <ptype>GLint</ptype> <name>param</name></param>
    </command>
    <command>
      <proto>void <name>glFragmentMaterialivEXT</name></proto>
      <param><ptype>GLenum</ptype> <name>face</name></param>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param>const <ptype>GLint</ptype> *<name>params</name></param>
    </command>
    <command>
      <proto>void <name>glGetFragmentLightfvEXT</name></proto>
      <param><ptype>GLenum</ptype> <name>light</name></param>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param><ptype>GLfloat</ptype> *<name>params</name></param>
    </command>
    <command>
      <proto>void <name>glGetFragmentLightivEXT</name></proto>
      <param><ptype>GLenum</ptype> <name>light</name></param>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param><ptype>GLint</ptype> *<name>params</name></param>
    </command>
    <command>
      <proto>void <name>glGetFragmentMaterialfvEXT</name></proto>
      <param><ptype>GLenum</ptype> <name>face</name></param>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param>const <ptype>GLfloat</ptype> *<name>params</name></param>
    </command>
    <command>
      <proto>void <name>glGetFragmentMaterialivEXT</name></proto>
      <param><ptype>GLenum</ptype> <name>face</name></param>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param>const <ptype>GLint</ptype> *<name>params</name></param>
    </command>
    <command>
      <proto>void <name>glLightEnviEXT</name></proto>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param><ptype>GLint</ptype> <name>param</name></param>
    </command>
    <command>
      <proto>void <name>glBeginSceneEXT</name></proto>
    </command>
    <command>
      <proto>void <name>glEndSceneEXT</name></proto>
    </command>
    <command>
      <proto>void <name>glBindArraySetEXT</name></proto>
      <param>const void *<name>arrayset</name></param>
    </command>
    <command>
      <proto>const void *<name>glCreateArraySetExt</name></proto>
    </command>
    <command>
      <proto>void <name>glDeleteArraySetsEXT</name></proto>
      <param><ptype>GLsizei</ptype> <name>n</name></param>
      <param>const void **<name>arrayset</name></param>
    </command>
    <command>
      <proto>void <name>glTexScissorFuncINTEL</name></proto>
      <param><ptype>GLenum</ptype> <name>target</name></param>
      <param><ptype>GLenum</ptype> <name>lfunc</name></param>
      <param><ptype>GLenum</ptype> <name>hfunc</name></param>
    </command>
    <command>
      <proto>void <name>glTexScissorINTEL</name></proto>
      <param><ptype>GLenum</ptype> <name>target</name></param>
      <param><ptype>GLclampf</ptype> <name>tlow</name></param>
      <param><ptype>GLclampf</ptype> <name>thigh</name></param>
    </command>
    <command>
      <proto><ptype>GLuint</ptype> <name>glBufferRegionEnabled</name></proto>
    </command>
    <command>
      <proto>void <name>glDeleteBufferRegion</name></proto>
      <param><ptype>GLenum</ptype> <name>region</name></param>
    </command>
    <command>
      <proto>void <name>glDrawBufferRegion</name></proto>
      <param><ptype>GLuint</ptype> <name>region</name></param>
      <param><ptype>GLint</ptype> <name>x</name></param>
      <param><ptype>GLint</ptype> <name>y</name></param>
      <param><ptype>GLsizei</ptype> <name>width</name></param>
      <param><ptype>GLsizei</ptype> <name>height</name></param>
      <param><ptype>GLint</ptype> <name>xDest</name></param>
      <param><ptype>GLint</ptype> <name>yDest</name></param>
    </command>
    <command>
      <proto><ptype>GLuint</ptype> <name>glNewBufferRegion</name></proto>
      <param><ptype>GLenum</ptype> <name>region</name></param>
    </command>
    <command>
      <proto>void <name>glReadBufferRegion</name></proto>
      <param><ptype>GLuint</ptype> <name>region</name></param>
      <param><ptype>GLint</ptype> <name>x</name></param>
      <param><ptype>GLint</ptype> <name>y</name></param>
      <param><ptype>GLsizei</ptype> <name>width</name></param>
      <param><ptype>GLsizei</ptype> <name>height</name></param>
    </command>
    <command>
      <proto>void <name>glStereoParameterfNV</name></proto>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param><ptype>GLfloat</ptype> <name>param</name></param>
    </command>
    <command>
      <proto>void <name>glStereoParameteriNV</name></proto>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param><ptype>GLint</ptype> <name>param</name></param>
    </command>
    <command>
      <proto>void <name>glCompressedTexImage3DNV</name></proto>
      <param><ptype>GLenum</ptype> <name>target</name></param>
      <param><ptype>GLint</ptype> <name>level</name></param>
      <param><ptype>GLenum</ptype> <name>internalformat</name></param>
      <param><ptype>GLsizei</ptype> <name>width</name></param>
      <param><ptype>GLsizei</ptype> <name>height</name></param>
      <param><ptype>GLsizei</ptype> <name>depth</name></param>
      <param><ptype>GLint</ptype> <name>border</name></param>
      <param><ptype>GLsizei</ptype> <name>imageSize</name></param>
      <param>const void *<name>data</name></param>
    </command>
    <command>
      <proto>void <name>glCompressedTexSubImage3DNV</name></proto>
      <param><ptype>GLenum</ptype> <name>target</name></param>
      <param><ptype>GLint</ptype> <name>level</name></param>
      <param><ptype>GLint</ptype> <name>xoffset</name></param>
      <param><ptype>GLint</ptype> <name>yoffset</name></param>
      <param><ptype>GLint</ptype> <name>zoffset</name></param>
      <param><ptype>GLsizei</ptype> <name>width</name></param>
      <param><ptype>GLsizei</ptype> <name>height</name></param>
      <param><ptype>GLsizei</ptype> <name>depth</name></param>
      <param><ptype>GLenum</ptype> <name>format</name></param>
      <param><ptype>GLsizei</ptype> <name>imageSize</name></param>
      <param>const void *<name>data</name></param>
    </command>
    <command>
      <proto>void <name>glCopyTexSubImage3DNV</name></proto>
      <param><ptype>GLenum</ptype> <name>target</name></param>
      <param><ptype>GLint</ptype> <name>level</name></param>
      <param><ptype>GLint</ptype> <name>xoffset</name></param>
      <param><ptype>GLint</ptype> <name>yoffset</name></param>
      <param><ptype>GLint</ptype> <name>zoffset</name></param>
      <param><ptype>GLint</ptype> <name>x</name></param>
      <param><ptype>GLint</ptype> <name>y</name></param>
      <param><ptype>GLsizei</ptype> <name>width</name></param>
      <param><ptype>GLsizei</ptype> <name>height</name></param>
    </command>
    <command>
      <proto>void <name>glFramebufferTextureLayerNV</name></proto>
      <param><ptype>GLenum</ptype> <name>target</name></param>
      <param><ptype>GLenum</ptype> <name>attachment</name></param>
      <param><ptype>GLuint</ptype> <name>texture</name></param>
      <param><ptype>GLint</ptype> <name>level</name></param>
      <param><ptype>GLint</ptype> <name>layer</name></param>
    </command>
    <command>
      <proto>void <name>glTexImage3DNV</name></proto>
      <param><ptype>GLenum</ptype> <name>target</name></param>
      <param><ptype>GLint</ptype> <name>level</name></param>
      <param><ptype>GLenum</ptype> <name>internalFormat</name></param>
      <param><ptype>GLsizei</ptype> <name>width</name></param>
      <param><ptype>GLsizei</ptype> <name>height</name></param>
      <param><ptype>GLsizei</ptype> <name>depth</name></param>
      <param><ptype>GLint</ptype> <name>border</name></param>
      <param><ptype>GLenum</ptype> <name>format</name></param>
      <param><ptype>GLenum</ptype> <name>type</name></param>
      <param>const void *<name>pixels</name></param>
    </command>
    <command>
      <proto>void <name>glTexSubImage3DNV</name></proto>
      <param><ptype>GLenum</ptype> <name>target</name></param>
      <param><ptype>GLint</ptype> <name>level</name></param>
      <param><ptype>GLint</ptype> <name>xoffset</name></param>
      <param><ptype>GLint</ptype> <name>yoffset</name></param>
      <param><ptype>GLint</ptype> <name>zoffset</name></param>
      <param><ptype>GLsizei</ptype> <name>width</name></param>
      <param><ptype>GLsizei</ptype> <name>height</name></param>
      <param><ptype>GLsizei</ptype> <name>depth</name></param>
      <param><ptype>GLenum</ptype> <name>format</name></param>
      <param><ptype>GLenum</ptype> <name>type</name></param>
      <param>const void *<name>pixels</name></param>
    </command>
    <command>
      <proto>const <ptype>GLchar</ptype> *<name>glErrorStringREGAL</name></proto>
      <param><ptype>GLenum</ptype> <name>error</name></param>
    </command>
    <command>
      <proto><ptype>GLboolean</ptype> <name>glGetExtensionREGAL</name></proto>
      <param>const <ptype>GLchar</ptype> *<name>ext</name></param>
    </command>
    <command>
      <proto><ptype>GLboolean</ptype> <name>glIsSupportedREGAL</name></proto>
      <param>const <ptype>GLchar</ptype> *<name>ext</name></param>
    </command>
    <command>
      <proto>void <name>glLogMessageCallbackREGAL</name></proto>
      <param><ptype>GLLOGPROCREGAL</ptype> <name>callback</name></param>
    </command>
    <command>
      <proto>void *<name>glGetProcAddressREGAL</name></proto>
      <param>const <ptype>GLchar</ptype> *<name>name</name></param>
    </command>
    <command>
      <proto>void <name>glInterleavedTextureCoordSetsSGIS</name></proto>
      <param><ptype>GLint</ptype> <name>factor</name></param>
    </command>
    <command>
      <proto>void <name>glSelectTextureCoordSetSGIS</name></proto>
      <param><ptype>GLenum</ptype> <name>target</name></param>
    </command>
    <command>
      <proto>void <name>glSelectTextureSGIS</name></proto>
      <param><ptype>GLenum</ptype> <name>target</name></param>
    </command>
    <command>
      <proto>void <name>glSelectTextureTransformSGIS</name></proto>
      <param><ptype>GLenum</ptype> <name>target</name></param>
    </command>
    <command>
      <proto>void <name>glMultisampleSubRectPosSGIS</name></proto>
      <param><ptype>GLint</ptype> <name>x</name></param>
      <param><ptype>GLint</ptype> <name>y</name></param>
    </command>
    <command>
      <proto>void <name>glAddressSpace</name></proto>
      <param><ptype>GLenum</ptype> <name>space</name></param>
      <param><ptype>GLbitfield</ptype> <name>mask</name></param>
    </command>
    <command>
      <proto><ptype>GLint</ptype> <name>glDataPipe</name></proto>
      <param><ptype>GLenum</ptype> <name>space</name></param>
    </command>
    <command>
      <proto>void <name>glFogLayersSGIX</name></proto>
      <param><ptype>GLsizei</ptype> <name>n</name></param>
      <param>const <ptype>GLfloat</ptype> *<name>points</name></param>
    </command>
    <command>
      <proto>void <name>glGetFogLayersSGIX</name></proto>
      <param><ptype>GLfloat</ptype> *<name>points</name></param>
    </command>
    <command>
      <proto>void <name>glTextureFogSGIX</name></proto>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
    </command>
    <command>
      <proto>void <name>glAllocMPEGPredictorsSGIX</name></proto>
      <param><ptype>GLsizei</ptype> <name>width</name></param>
      <param><ptype>GLsizei</ptype> <name>height</name></param>
      <param><ptype>GLsizei</ptype> <name>n</name></param>
      <param><ptype>GLuint</ptype> *<name>predictors</name></param>
    </command>
    <command>
      <proto>void <name>glDeleteMPEGPredictorsSGIX</name></proto>
      <param><ptype>GLsizei</ptype> <name>n</name></param>
      <param><ptype>GLuint</ptype> *<name>predictors</name></param>
    </command>
    <command>
      <proto>void <name>glGenMPEGPredictorsSGIX</name></proto>
      <param><ptype>GLsizei</ptype> <name>n</name></param>
      <param><ptype>GLuint</ptype> *<name>predictors</name></param>
    </command>
    <command>
      <proto>void <name>glGetMPEGParameterfvSGIX</name></proto>
      <param><ptype>GLenum</ptype> <name>target</name></param>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param><ptype>GLfloat</ptype> *<name>params</name></param>
    </command>
    <command>
      <proto>void <name>glGetMPEGParameterivSGIX</name></proto>
      <param><ptype>GLenum</ptype> <name>target</name></param>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param><ptype>GLint</ptype> *<name>params</name></param>
    </command>
    <command>
      <proto>void <name>glGetMPEGPredictorSGIX</name></proto>
      <param><ptype>GLenum</ptype> <name>target</name></param>
      <param><ptype>GLenum</ptype> <name>format</name></param>
      <param><ptype>GLenum</ptype> <name>type</name></param>
      <param>void *<name>pixels</name></param>
    </command>
    <command>
      <proto>void <name>glGetMPEGQuantTableubv</name></proto>
      <param><ptype>GLenum</ptype> <name>target</name></param>
      <param><ptype>GLubyte</ptype> *<name>values</name></param>
    </command>
    <command>
      <proto><ptype>GLboolean</ptype> <name>glIsMPEGPredictorSGIX</name></proto>
      <param><ptype>GLuint</ptype> <name>predictor</name></param>
    </command>
    <command>
      <proto>void <name>glMPEGPredictorSGIX</name></proto>
      <param><ptype>GLenum</ptype> <name>target</name></param>
      <param><ptype>GLenum</ptype> <name>format</name></param>
      <param><ptype>GLenum</ptype> <name>type</name></param>
      <param>void *<name>pixels</name></param>
    </command>
    <command>
      <proto>void <name>glMPEGQuantTableubv</name></proto>
      <param><ptype>GLenum</ptype> <name>target</name></param>
      <param><ptype>GLubyte</ptype> *<name>values</name></param>
    </command>
    <command>
      <proto>void <name>glSwapMPEGPredictorsSGIX</name></proto>
      <param><ptype>GLenum</ptype> <name>target0</name></param>
      <param><ptype>GLenum</ptype> <name>target1</name></param>
    </command>
    <command>
      <proto>void <name>glGetNonlinLightfvSGIX</name></proto>
      <param><ptype>GLenum</ptype> <name>light</name></param>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param><ptype>GLint</ptype> *<name>terms</name></param>
      <param><ptype>GLfloat</ptype> *<name>data</name></param>
    </command>
    <command>
      <proto>void <name>glGetNonlinMaterialfvSGIX</name></proto>
      <param><ptype>GLenum</ptype> <name>face</name></param>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param><ptype>GLint</ptype> *<name>terms</name></param>
      <param>const <ptype>GLfloat</ptype> *<name>data</name></param>
    </command>
    <command>
      <proto>void <name>glNonlinLightfvSGIX</name></proto>
      <param><ptype>GLenum</ptype> <name>light</name></param>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param><ptype>GLint</ptype> <name>terms</name></param>
      <param><ptype>GLfloat</ptype> *<name>params</name></param>
    </command>
    <command>
      <proto>void <name>glNonlinMaterialfvSGIX</name></proto>
      <param><ptype>GLenum</ptype> <name>face</name></param>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param><ptype>GLint</ptype> <name>terms</name></param>
      <param>const <ptype>GLfloat</ptype> *<name>params</name></param>
    </command>
    <command>
      <proto>void <name>glMeshBreadthSGIX</name></proto>
      <param><ptype>GLint</ptype> <name>breadth</name></param>
    </command>
    <command>
      <proto>void <name>glMeshStrideSGIX</name></proto>
      <param><ptype>GLint</ptype> <name>stride</name></param>
    </command>
    <command>
      <proto>void <name>glGetVectorOperationSGIX</name></proto>
      <param><ptype>GLenum</ptype> <name>operation</name></param>
    </command>
    <command>
      <proto>void <name>glVectorOperationSGIX</name></proto>
      <param><ptype>GLenum</ptype> <name>operation</name></param>
    </command>
    <command>
      <proto><ptype>GLboolean</ptype> <name>glAreVertexArraysResidentSGIX</name></proto>
      <param><ptype>GLsizei</ptype> <name>n</name></param>
      <param>const <ptype>GLuint</ptype> *<name>arrays</name></param>
      <param><ptype>GLboolean</ptype> *<name>residences</name></param>
    </command>
    <command>
      <proto>void <name>glBindVertexArraySGIX</name></proto>
      <param><ptype>GLuint</ptype> <name>array</name></param>
    </command>
    <command>
      <proto>void <name>glDeleteVertexArraysSGIX</name></proto>
      <param><ptype>GLsizei</ptype> <name>n</name></param>
      <param>const <ptype>GLuint</ptype> *<name>arrays</name></param>
    </command>
    <command>
      <proto>void <name>glGenVertexArraysSGIX</name></proto>
      <param><ptype>GLsizei</ptype> <name>n</name></param>
      <param><ptype>GLuint</ptype> *<name>arrays</name></param>
    </command>
    <command>
      <proto><ptype>GLboolean</ptype> <name>glIsVertexArraySGIX</name></proto>
      <param><ptype>GLuint</ptype> <name>array</name></param>
    </command>
    <command>
      <proto>void <name>glPrioritizeVertexArraysSGIX</name></proto>
      <param><ptype>GLsizei</ptype> <name>n</name></param>
      <param>const <ptype>GLuint</ptype> *<name>arrays</name></param>
      <param>const <ptype>GLclampf</ptype> *<name>priorities</name></param>
    </command>
    <command>
      <proto>void <name>glGetPixelTransformParameterfvSGI</name></proto>
      <param><ptype>GLenum</ptype> <name>target</name></param>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param><ptype>GLfloat</ptype> *<name>params</name></param>
    </command>
    <command>
      <proto>void <name>glGetPixelTransformParameterivSGI</name></proto>
      <param><ptype>GLenum</ptype> <name>target</name></param>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param><ptype>GLint</ptype> *<name>params</name></param>
    </command>
    <command>
      <proto>void <name>glPixelTransformParameterfSGI</name></proto>
      <param><ptype>GLenum</ptype> <name>target</name></param>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param><ptype>GLfloat</ptype> <name>param</name></param>
    </command>
    <command>
      <proto>void <name>glPixelTransformParameterfvSGI</name></proto>
      <param><ptype>GLenum</ptype> <name>target</name></param>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param>const <ptype>GLfloat</ptype> *<name>params</name></param>
    </command>
    <command>
      <proto>void <name>glPixelTransformParameteriSGI</name></proto>
      <param><ptype>GLenum</ptype> <name>target</name></param>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param><ptype>GLint</ptype> <name>param</name></param>
    </command>
    <command>
      <proto>void <name>glPixelTransformParameterivSGI</name></proto>
      <param><ptype>GLenum</ptype> <name>target</name></param>
      <param><ptype>GLenum</ptype> <name>pname</name></param>
      <param>const <ptype>GLint</ptype> *<name>params</name></param>
    </command>
    <command>
      <proto>void <name>glPixelTransformSGI</name></proto>
      <param><ptype>GLenum</ptype> <name>target</name></param>
    </command>
    <command>
      <proto>void <name>glReadVideoPixelsSUN</name></proto>
      <param><ptype>GLint</ptype> <name>x</name></param>
      <param><ptype>GLint</ptype> <name>y</name></param>
      <param><ptype>GLsizei</ptype> <name>width</name></param>
      <param><ptype>GLsizei</ptype> <name>height</name></param>
      <param><ptype>GLenum</ptype> <name>format</name></param>
      <param><ptype>GLenum</ptype> <name>type</name></param>
      <param>void *<name>pixels</name></param>
    </command>
    <command>
      <proto>void <name>glAddSwapHintRectWIN</name></proto>
      <param><ptype>GLint</ptype> <name>x</name></param>
      <param><ptype>GLint</ptype> <name>y</name></param>
      <param><ptype>GLsizei</ptype> <name>width</name></param>
      <param><ptype>GLsizei</ptype> <name>height</name></param>
    </command>
    <command>
      <proto>void <name>glXBindTexImageATI</name></proto>
      <param><ptype>Display</ptype> *<name>dpy</name></param>
      <param><ptype>GLXPbuffer</ptype> <name>pbuf</name></param>
      <param>int <name>buffer</name></param>
    </command>
    <command>
      <proto>void <name>glXDrawableAttribATI</name></proto>
      <param><ptype>Display</ptype> *<name>dpy</name></param>
      <param><ptype>GLXDrawable</ptype> <name>draw</name></param>
      <param>const int *<name>attrib_list</name></param>
    </command>
    <command>
      <proto>void <name>glXReleaseTexImageATI</name></proto>
      <param><ptype>Display</ptype> *<name>dpy</name></param>
      <param><ptype>GLXPbuffer</ptype> <name>pbuf</name></param>
      <param>int <name>buffer</name></param>
    </command>
    <command>
      <proto>void *<name>glXAllocateMemoryNV</name></proto>
      <param><ptype>GLsizei</ptype> <name>size</name></param>
      <param><ptype>GLfloat</ptype> <name>readFrequency</name></param>
      <param><ptype>GLfloat</ptype> <name>writeFrequency</name></param>
      <param><ptype>GLfloat</ptype> <name>priority</name></param>
    </command>
    <command>
      <proto>void <name>glXFreeMemoryNV</name></proto>
      <param>void *<name>pointer</name></param>
    </command>
    <command>
      <proto>int <name>glXGetVideoResizeSUN</name></proto>
      <param><ptype>Display</ptype> *<name>display</name></param>
      <param><ptype>GLXDrawable</ptype> <name>window</name></param>
      <param>float *<name>factor</name></param>
    </command>
    <command>
      <proto>int <name>glXVideoResizeSUN</name></proto>
      <param><ptype>Display</ptype> *<name>display</name></param>
      <param><ptype>GLXDrawable</ptype> <name>window</name></param>
      <param>float <name>factor</name></param>
    </command>
    <command>
      <proto>void <name>glNamedFramebufferTextureMultiviewOVR</name></proto>
      <param><ptype>GLuint</ptype> <name>framebuffer</name></param>
      <param><ptype>GLenum</ptype> <name>attachment</name></param>
      <param><ptype>GLuint</ptype> <name>texture</name></param>
      <param><ptype>GLint</ptype> <name>level</name></param>
      <param><ptype>GLint</ptype> <name>baseViewIndex</name></param>
      <param><ptype>GLsizei</ptype> <name>numViews</name></param>
    </command>
  </commands>
  <!-- GLEW's flag for OpenGL 1.2.1 (the ARB imaging revision): true wherever 1.2 is. -->
  <feature api="gl" name="GL_VERSION_1_2_1" number="1.2"/>
  <extensions>
    <!-- The revision of GL_OVR_multiview that Debian's gl.xml predates. -->
    <extension name="GL_OVR_multiview" extends="true">
      <require comment="Supported only if OpenGL 4.5 or ARB_direct_state_access is supported">
        <command name="glNamedFramebufferTextureMultiviewOVR"/>
      </require>
    </extension>
    <extension name="GL_AMD_gpu_shader_half_float_fetch" supported="gl">
      <require>
        <enum name="GL_FLOAT16_SAMPLER_1D_AMD"/>
        <enum name="GL_FLOAT16_SAMPLER_2D_AMD"/>
        <enum name="GL_FLOAT16_SAMPLER_3D_AMD"/>
        <enum name="GL_FLOAT16_SAMPLER_CUBE_AMD"/>
        <enum name="GL_FLOAT16_SAMPLER_2D_RECT_AMD"/>
        <enum name="GL_FLOAT16_SAMPLER_1D_ARRAY_AMD"/>
        <enum name="GL_FLOAT16_SAMPLER_2D_ARRAY_AMD"/>
        <enum name="GL_FLOAT16_SAMPLER_CUBE_MAP_ARRAY_AMD"/>
        <enum name="GL_FLOAT16_SAMPLER_BUFFER_AMD"/>
        <enum name="GL_FLOAT16_SAMPLER_2D_MULTISAMPLE_AMD"/>
        <enum name="GL_FLOAT16_SAMPLER_2D_MULTISAMPLE_ARRAY_AMD"/>
        <enum name="GL_FLOAT16_SAMPLER_1D_SHADOW_AMD"/>
        <enum name="GL_FLOAT16_SAMPLER_2D_SHADOW_AMD"/>
        <enum name="GL_FLOAT16_SAMPLER_2D_RECT_SHADOW_AMD"/>
        <enum name="GL_FLOAT16_SAMPLER_1D_ARRAY_SHADOW_AMD"/>
        <enum name="GL_FLOAT16_SAMPLER_2D_ARRAY_SHADOW_AMD"/>
        <enum name="GL_FLOAT16_SAMPLER_CUBE_SHADOW_AMD"/>
        <enum name="GL_FLOAT16_SAMPLER_CUBE_MAP_ARRAY_SHADOW_AMD"/>
        <enum name="GL_FLOAT16_IMAGE_1D_AMD"/>
        <enum name="GL_FLOAT16_IMAGE_2D_AMD"/>
        <enum name="GL_FLOAT16_IMAGE_3D_AMD"/>
        <enum name="GL_FLOAT16_IMAGE_2D_RECT_AMD"/>
        <enum name="GL_FLOAT16_IMAGE_CUBE_AMD"/>
        <enum name="GL_FLOAT16_IMAGE_1D_ARRAY_AMD"/>
        <enum name="GL_FLOAT16_IMAGE_2D_ARRAY_AMD"/>
        <enum name="GL_FLOAT16_IMAGE_CUBE_MAP_ARRAY_AMD"/>
        <enum name="GL_FLOAT16_IMAGE_BUFFER_AMD"/>
        <enum name="GL_FLOAT16_IMAGE_2D_MULTISAMPLE_AMD"/>
        <enum name="GL_FLOAT16_IMAGE_2D_MULTISAMPLE_ARRAY_AMD"/>
      </require>
    </extension>
    <extension name="GL_AMD_shader_stencil_value_export" supported="gl">
    </extension>
    <extension name="GL_ANGLE_texture_compression_dxt1" supported="gl">
      <require>
        <enum name="GL_COMPRESSED_RGB_S3TC_DXT1_ANGLE"/>
        <enum name="GL_COMPRESSED_RGBA_S3TC_DXT1_ANGLE"/>
        <enum name="GL_COMPRESSED_RGBA_S3TC_DXT3_ANGLE"/>
        <enum name="GL_COMPRESSED_RGBA_S3TC_DXT5_ANGLE"/>
      </require>
    </extension>
    <extension name="GL_ANGLE_timer_query" supported="gl">
      <require>
        <enum name="GL_QUERY_COUNTER_BITS_ANGLE"/>
        <enum name="GL_CURRENT_QUERY_ANGLE"/>
        <enum name="GL_QUERY_RESULT_ANGLE"/>
        <enum name="GL_QUERY_RESULT_AVAILABLE_ANGLE"/>
        <enum name="GL_TIME_ELAPSED_ANGLE"/>
        <enum name="GL_TIMESTAMP_ANGLE"/>
        <command name="glBeginQueryANGLE"/>
        <command name="glDeleteQueriesANGLE"/>
        <command name="glEndQueryANGLE"/>
        <command name="glGenQueriesANGLE"/>
        <command name="glGetQueryObjecti64vANGLE"/>
        <command name="glGetQueryObjectivANGLE"/>
        <command name="glGetQueryObjectui64vANGLE"/>
        <command name="glGetQueryObjectuivANGLE"/>
        <command name="glGetQueryivANGLE"/>
        <command name="glIsQueryANGLE"/>
        <command name="glQueryCounterANGLE"/>
      </require>
    </extension>
    <extension name="GL_APPLE_pixel_buffer" supported="gl">
      <require>
        <enum name="GL_MIN_PBUFFER_VIEWPORT_DIMS_APPLE"/>
      </require>
    </extension>
    <extension name="GL_ARB_robustness_application_isolation" supported="gl">
    </extension>
    <extension name="GL_ARB_robustness_share_group_isolation" supported="gl">
    </extension>
    <extension name="GL_ATIX_point_sprites" supported="gl">
      <require>
        <enum name="GL_TEXTURE_POINT_MODE_ATIX"/>
        <enum name="GL_TEXTURE_POINT_ONE_COORD_ATIX"/>
        <enum name="GL_TEXTURE_POINT_SPRITE_ATIX"/>
        <enum name="GL_POINT_SPRITE_CULL_MODE_ATIX"/>
        <enum name="GL_POINT_SPRITE_CULL_CENTER_ATIX"/>
        <enum name="GL_POINT_SPRITE_CULL_CLIP_ATIX"/>
      </require>
    </extension>
    <extension name="GL_ATIX_texture_env_combine3" supported="gl">
      <require>
        <enum name="GL_MODULATE_ADD_ATIX"/>
        <enum name="GL_MODULATE_SIGNED_ADD_ATIX"/>
        <enum name="GL_MODULATE_SUBTRACT_ATIX"/>
      </require>
    </extension>
    <extension name="GL_ATIX_texture_env_route" supported="gl">
      <require>
        <enum name="GL_SECONDARY_COLOR_ATIX"/>
        <enum name="GL_TEXTURE_OUTPUT_RGB_ATIX"/>
        <enum name="GL_TEXTURE_OUTPUT_ALPHA_ATIX"/>
      </require>
    </extension>
    <extension name="GL_ATIX_vertex_shader_output_point_size" supported="gl">
      <require>
        <enum name="GL_OUTPUT_POINT_SIZE_ATIX"/>
      </require>
    </extension>
    <extension name="GL_ATI_shader_texture_lod" supported="gl">
    </extension>
    <extension name="GL_ATI_texture_compression_3dc" supported="gl">
      <require>
        <enum name="GL_COMPRESSED_LUMINANCE_ALPHA_3DC_ATI"/>
      </require>
    </extension>
    <extension name="GL_EXT_Cg_shader" supported="gl">
      <require>
        <enum name="GL_CG_VERTEX_SHADER_EXT"/>
        <enum name="GL_CG_FRAGMENT_SHADER_EXT"/>
      </require>
    </extension>
    <extension name="GL_EXT_EGL_image_external_wrap_modes" supported="gl">
    </extension>
    <extension name="GL_EXT_compressed_ETC1_RGB8_sub_texture" supported="gl">
    </extension>
    <extension name="GL_EXT_frag_depth" supported="gl">
    </extension>
    <extension name="GL_EXT_fragment_lighting" supported="gl">
      <require>
        <enum name="GL_FRAGMENT_LIGHTING_EXT"/>
        <enum name="GL_FRAGMENT_COLOR_MATERIAL_EXT"/>
        <enum name="GL_FRAGMENT_COLOR_MATERIAL_FACE_EXT"/>
        <enum name="GL_FRAGMENT_COLOR_MATERIAL_PARAMETER_EXT"/>
        <enum name="GL_MAX_FRAGMENT_LIGHTS_EXT"/>
        <enum name="GL_MAX_ACTIVE_LIGHTS_EXT"/>
        <enum name="GL_CURRENT_RASTER_NORMAL_EXT"/>
        <enum name="GL_LIGHT_ENV_MODE_EXT"/>
        <enum name="GL_FRAGMENT_LIGHT_MODEL_LOCAL_VIEWER_EXT"/>
        <enum name="GL_FRAGMENT_LIGHT_MODEL_TWO_SIDE_EXT"/>
        <enum name="GL_FRAGMENT_LIGHT_MODEL_AMBIENT_EXT"/>
        <enum name="GL_FRAGMENT_LIGHT_MODEL_NORMAL_INTERPOLATION_EXT"/>
        <enum name="GL_FRAGMENT_LIGHT0_EXT"/>
        <enum name="GL_FRAGMENT_LIGHT7_EXT"/>
        <command name="glFragmentColorMaterialEXT"/>
        <command name="glFragmentLightModelfEXT"/>
        <command name="glFragmentLightModelfvEXT"/>
        <command name="glFragmentLightModeliEXT"/>
        <command name="glFragmentLightModelivEXT"/>
        <command name="glFragmentLightfEXT"/>
        <command name="glFragmentLightfvEXT"/>
        <command name="glFragmentLightiEXT"/>
        <command name="glFragmentLightivEXT"/>
        <command name="glFragmentMaterialfEXT"/>
        <command name="glFragmentMaterialfvEXT"/>
        <command name="glFragmentMaterialiEXT"/>
        <command name="glFragmentMaterialivEXT"/>
        <command name="glGetFragmentLightfvEXT"/>
        <command name="glGetFragmentLightivEXT"/>
        <command name="glGetFragmentMaterialfvEXT"/>
        <command name="glGetFragmentMaterialivEXT"/>
        <command name="glLightEnviEXT"/>
      </require>
    </extension>
    <extension name="GL_EXT_multiple_textures" supported="gl">
    </extension>
    <extension name="GL_EXT_multisample_compatibility" supported="gl">
      <require>
        <enum name="GL_MULTISAMPLE_EXT"/>
        <enum name="GL_SAMPLE_ALPHA_TO_ONE_EXT"/>
      </require>
    </extension>
    <extension name="GL_EXT_scene_marker" supported="gl">
      <require>
        <command name="glBeginSceneEXT"/>
        <command name="glEndSceneEXT"/>
      </require>
    </extension>
    <extension name="GL_EXT_static_vertex_array" supported="gl">
    </extension>
    <extension name="GL_EXT_texture_compression_astc_decode_mode_rgb9e5" supported="gl">
      <require>
        <enum name="GL_TEXTURE_ASTC_DECODE_PRECISION_EXT"/>
      </require>
    </extension>
    <extension name="GL_EXT_texture_edge_clamp" supported="gl">
      <require>
        <enum name="GL_CLAMP_TO_EDGE_EXT"/>
      </require>
    </extension>
    <extension name="GL_EXT_texture_env" supported="gl">
    </extension>
    <extension name="GL_EXT_texture_rectangle" supported="gl">
      <require>
        <enum name="GL_TEXTURE_RECTANGLE_EXT"/>
        <enum name="GL_TEXTURE_BINDING_RECTANGLE_EXT"/>
        <enum name="GL_PROXY_TEXTURE_RECTANGLE_EXT"/>
        <enum name="GL_MAX_RECTANGLE_TEXTURE_SIZE_EXT"/>
      </require>
    </extension>
    <extension name="GL_EXT_vertex_array_setXXX" supported="gl">
      <require>
        <command name="glBindArraySetEXT"/>
        <command name="glCreateArraySetExt"/>
        <command name="glDeleteArraySetsEXT"/>
      </require>
    </extension>
    <extension name="GL_INTEL_shader_integer_functions2" supported="gl">
    </extension>
    <extension name="GL_INTEL_texture_scissor" supported="gl">
      <require>
        <command name="glTexScissorFuncINTEL"/>
        <command name="glTexScissorINTEL"/>
      </require>
    </extension>
    <extension name="GL_KTX_buffer_region" supported="gl">
      <require>
        <enum name="GL_KTX_FRONT_REGION"/>
        <enum name="GL_KTX_BACK_REGION"/>
        <enum name="GL_KTX_Z_REGION"/>
        <enum name="GL_KTX_STENCIL_REGION"/>
        <command name="glBufferRegionEnabled"/>
        <command name="glDeleteBufferRegion"/>
        <command name="glDrawBufferRegion"/>
        <command name="glNewBufferRegion"/>
        <command name="glReadBufferRegion"/>
      </require>
    </extension>
    <extension name="GL_NV_3dvision_settings" supported="gl">
      <require>
        <enum name="GL_3DVISION_STEREO_NV"/>
        <enum name="GL_STEREO_SEPARATION_NV"/>
        <enum name="GL_STEREO_CONVERGENCE_NV"/>
        <enum name="GL_STEREO_CUTOFF_NV"/>
        <enum name="GL_STEREO_PROJECTION_NV"/>
        <enum name="GL_STEREO_PROJECTION_PERSPECTIVE_NV"/>
        <enum name="GL_STEREO_PROJECTION_ORTHO_NV"/>
        <command name="glStereoParameterfNV"/>
        <command name="glStereoParameteriNV"/>
      </require>
    </extension>
    <extension name="GL_NV_EGL_stream_consumer_external" supported="gl">
      <require>
        <enum name="GL_TEXTURE_EXTERNAL_OES"/>
        <enum name="GL_SAMPLER_EXTERNAL_OES"/>
        <enum name="GL_TEXTURE_BINDING_EXTERNAL_OES"/>
        <enum name="GL_REQUIRED_TEXTURE_IMAGE_UNITS_OES"/>
      </require>
    </extension>
    <extension name="GL_NV_bgr" supported="gl">
      <require>
        <enum name="GL_BGR_NV"/>
      </require>
    </extension>
    <extension name="GL_NV_depth_range_unclamped" supported="gl">
      <require>
        <enum name="GL_SAMPLE_COUNT_BITS_NV"/>
        <enum name="GL_CURRENT_SAMPLE_COUNT_QUERY_NV"/>
        <enum name="GL_QUERY_RESULT_NV"/>
        <enum name="GL_QUERY_RESULT_AVAILABLE_NV"/>
        <enum name="GL_SAMPLE_COUNT_NV"/>
      </require>
    </extension>
    <extension name="GL_NV_gpu_program_fp64" supported="gl">
    </extension>
    <extension name="GL_NV_pack_subimage" supported="gl">
      <require>
        <enum name="GL_PACK_ROW_LENGTH_NV"/>
        <enum name="GL_PACK_SKIP_ROWS_NV"/>
        <enum name="GL_PACK_SKIP_PIXELS_NV"/>
      </require>
    </extension>
    <extension name="GL_NV_packed_float" supported="gl">
      <require>
        <enum name="GL_R11F_G11F_B10F_NV"/>
        <enum name="GL_UNSIGNED_INT_10F_11F_11F_REV_NV"/>
      </require>
    </extension>
    <extension name="GL_NV_packed_float_linear" supported="gl">
      <require>
        <enum name="GL_R11F_G11F_B10F_NV"/>
        <enum name="GL_UNSIGNED_INT_10F_11F_11F_REV_NV"/>
      </require>
    </extension>
    <extension name="GL_NV_platform_binary" supported="gl">
      <require>
        <enum name="GL_NVIDIA_PLATFORM_BINARY_NV"/>
      </require>
    </extension>
    <extension name="GL_NV_texture_array" supported="gl">
      <require>
        <enum name="GL_UNPACK_SKIP_IMAGES_NV"/>
        <enum name="GL_UNPACK_IMAGE_HEIGHT_NV"/>
        <enum name="GL_MAX_ARRAY_TEXTURE_LAYERS_NV"/>
        <enum name="GL_TEXTURE_2D_ARRAY_NV"/>
        <enum name="GL_TEXTURE_BINDING_2D_ARRAY_NV"/>
        <enum name="GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER_NV"/>
        <enum name="GL_SAMPLER_2D_ARRAY_NV"/>
        <command name="glCompressedTexImage3DNV"/>
        <command name="glCompressedTexSubImage3DNV"/>
        <command name="glCopyTexSubImage3DNV"/>
        <command name="glFramebufferTextureLayerNV"/>
        <command name="glTexImage3DNV"/>
        <command name="glTexSubImage3DNV"/>
      </require>
    </extension>
    <extension name="GL_NV_texture_compression_latc" supported="gl">
      <require>
        <enum name="GL_COMPRESSED_LUMINANCE_LATC1_NV"/>
        <enum name="GL_COMPRESSED_SIGNED_LUMINANCE_LATC1_NV"/>
        <enum name="GL_COMPRESSED_LUMINANCE_ALPHA_LATC2_NV"/>
        <enum name="GL_COMPRESSED_SIGNED_LUMINANCE_ALPHA_LATC2_NV"/>
      </require>
    </extension>
    <extension name="GL_NV_texture_compression_s3tc" supported="gl">
      <require>
        <enum name="GL_COMPRESSED_RGB_S3TC_DXT1_NV"/>
        <enum name="GL_COMPRESSED_RGBA_S3TC_DXT1_NV"/>
        <enum name="GL_COMPRESSED_RGBA_S3TC_DXT3_NV"/>
        <enum name="GL_COMPRESSED_RGBA_S3TC_DXT5_NV"/>
      </require>
    </extension>
    <extension name="GL_OES_depth_texture_cube_map" supported="gl">
      <require>
        <enum name="GL_UNSIGNED_SHORT"/>
        <enum name="GL_UNSIGNED_INT"/>
        <enum name="GL_DEPTH_COMPONENT"/>
        <enum name="GL_DEPTH_STENCIL_OES"/>
        <enum name="GL_DEPTH24_STENCIL8_OES"/>
      </require>
    </extension>
    <extension name="GL_REGAL_ES1_0_compatibility" supported="gl">
      <require>
        <command name="glAlphaFuncx"/>
        <command name="glClearColorx"/>
        <command name="glClearDepthx"/>
        <command name="glColor4x"/>
        <command name="glDepthRangex"/>
        <command name="glFogx"/>
        <command name="glFogxv"/>
        <command name="glFrustumf"/>
        <command name="glFrustumx"/>
        <command name="glLightModelx"/>
        <command name="glLightModelxv"/>
        <command name="glLightx"/>
        <command name="glLightxv"/>
        <command name="glLineWidthx"/>
        <command name="glLoadMatrixx"/>
        <command name="glMaterialx"/>
        <command name="glMaterialxv"/>
        <command name="glMultMatrixx"/>
        <command name="glMultiTexCoord4x"/>
        <command name="glNormal3x"/>
        <command name="glOrthof"/>
        <command name="glOrthox"/>
        <command name="glPointSizex"/>
        <command name="glPolygonOffsetx"/>
        <command name="glRotatex"/>
        <command name="glSampleCoveragex"/>
        <command name="glScalex"/>
        <command name="glTexEnvx"/>
        <command name="glTexEnvxv"/>
        <command name="glTexParameterx"/>
        <command name="glTranslatex"/>
      </require>
    </extension>
    <extension name="GL_REGAL_ES1_1_compatibility" supported="gl">
      <require>
        <command name="glClipPlanef"/>
        <command name="glClipPlanex"/>
        <command name="glGetClipPlanef"/>
        <command name="glGetClipPlanex"/>
        <command name="glGetFixedv"/>
        <command name="glGetLightxv"/>
        <command name="glGetMaterialxv"/>
        <command name="glGetTexEnvxv"/>
        <command name="glGetTexParameterxv"/>
        <command name="glPointParameterx"/>
        <command name="glPointParameterxv"/>
        <command name="glPointSizePointerOES"/>
        <command name="glTexParameterxv"/>
      </require>
    </extension>
    <extension name="GL_REGAL_enable" supported="gl">
      <require>
        <enum name="GL_ERROR_REGAL"/>
        <enum name="GL_DEBUG_REGAL"/>
        <enum name="GL_LOG_REGAL"/>
        <enum name="GL_EMULATION_REGAL"/>
        <enum name="GL_DRIVER_REGAL"/>
        <enum name="GL_MISSING_REGAL"/>
        <enum name="GL_TRACE_REGAL"/>
        <enum name="GL_CACHE_REGAL"/>
        <enum name="GL_CODE_REGAL"/>
        <enum name="GL_STATISTICS_REGAL"/>
      </require>
    </extension>
    <extension name="GL_REGAL_error_string" supported="gl">
      <require>
        <command name="glErrorStringREGAL"/>
      </require>
    </extension>
    <extension name="GL_REGAL_extension_query" supported="gl">
      <require>
        <command name="glGetExtensionREGAL"/>
        <command name="glIsSupportedREGAL"/>
      </require>
    </extension>
    <extension name="GL_REGAL_log" supported="gl">
      <require>
        <enum name="GL_LOG_ERROR_REGAL"/>
        <enum name="GL_LOG_WARNING_REGAL"/>
        <enum name="GL_LOG_INFO_REGAL"/>
        <enum name="GL_LOG_APP_REGAL"/>
        <enum name="GL_LOG_DRIVER_REGAL"/>
        <enum name="GL_LOG_INTERNAL_REGAL"/>
        <enum name="GL_LOG_DEBUG_REGAL"/>
        <enum name="GL_LOG_STATUS_REGAL"/>
        <enum name="GL_LOG_HTTP_REGAL"/>
        <command name="glLogMessageCallbackREGAL"/>
      </require>
    </extension>
    <extension name="GL_REGAL_proc_address" supported="gl">
      <require>
        <command name="glGetProcAddressREGAL"/>
      </require>
    </extension>
    <extension name="GL_SGIS_clip_band_hint" supported="gl">
    </extension>
    <extension name="GL_SGIS_color_range" supported="gl">
      <require>
        <enum name="GL_EXTENDED_RANGE_SGIS"/>
        <enum name="GL_MIN_RED_SGIS"/>
        <enum name="GL_MAX_RED_SGIS"/>
        <enum name="GL_MIN_GREEN_SGIS"/>
        <enum name="GL_MAX_GREEN_SGIS"/>
        <enum name="GL_MIN_BLUE_SGIS"/>
        <enum name="GL_MAX_BLUE_SGIS"/>
        <enum name="GL_MIN_ALPHA_SGIS"/>
        <enum name="GL_MAX_ALPHA_SGIS"/>
      </require>
    </extension>
    <extension name="GL_SGIS_line_texgen" supported="gl">
    </extension>
    <extension name="GL_SGIS_multitexture" supported="gl">
      <require>
        <enum name="GL_SELECTED_TEXTURE_SGIS"/>
        <enum name="GL_SELECTED_TEXTURE_COORD_SET_SGIS"/>
        <enum name="GL_SELECTED_TEXTURE_TRANSFORM_SGIS"/>
        <enum name="GL_MAX_TEXTURES_SGIS"/>
        <enum name="GL_MAX_TEXTURE_COORD_SETS_SGIS"/>
        <enum name="GL_TEXTURE_COORD_SET_INTERLEAVE_FACTOR_SGIS"/>
        <enum name="GL_TEXTURE_ENV_COORD_SET_SGIS"/>
        <enum name="GL_TEXTURE0_SGIS"/>
        <enum name="GL_TEXTURE1_SGIS"/>
        <enum name="GL_TEXTURE2_SGIS"/>
        <enum name="GL_TEXTURE3_SGIS"/>
        <command name="glInterleavedTextureCoordSetsSGIS"/>
        <command name="glSelectTextureCoordSetSGIS"/>
        <command name="glSelectTextureSGIS"/>
        <command name="glSelectTextureTransformSGIS"/>
      </require>
    </extension>
    <extension name="GL_SGIS_shared_multisample" supported="gl">
      <require>
        <command name="glMultisampleSubRectPosSGIS"/>
      </require>
    </extension>
    <extension name="GL_SGIX_bali_g_instruments" supported="gl">
      <require>
        <enum name="GL_BALI_NUM_TRIS_CULLED_INSTRUMENT"/>
        <enum name="GL_BALI_NUM_PRIMS_CLIPPED_INSTRUMENT"/>
        <enum name="GL_BALI_NUM_PRIMS_REJECT_INSTRUMENT"/>
        <enum name="GL_BALI_NUM_PRIMS_CLIP_RESULT_INSTRUMENT"/>
      </require>
    </extension>
    <extension name="GL_SGIX_bali_r_instruments" supported="gl">
      <require>
        <enum name="GL_BALI_FRAGMENTS_GENERATED_INSTRUMENT"/>
        <enum name="GL_BALI_DEPTH_PASS_INSTRUMENT"/>
        <enum name="GL_BALI_R_CHIP_COUNT"/>
      </require>
    </extension>
    <extension name="GL_SGIX_bali_timer_instruments" supported="gl">
    </extension>
    <extension name="GL_SGIX_blend_cadd" supported="gl">
      <require>
        <enum name="GL_FUNC_COMPLEX_ADD_EXT"/>
      </require>
    </extension>
    <extension name="GL_SGIX_blend_cmultiply" supported="gl">
      <require>
        <enum name="GL_FUNC_COMPLEX_MULTIPLY_EXT"/>
      </require>
    </extension>
    <extension name="GL_SGIX_color_matrix_accuracy" supported="gl">
      <require>
        <enum name="GL_COLOR_MATRIX_HINT"/>
      </require>
    </extension>
    <extension name="GL_SGIX_color_table_index_mode" supported="gl">
    </extension>
    <extension name="GL_SGIX_complex_polar" supported="gl">
    </extension>
    <extension name="GL_SGIX_cube_map" supported="gl">
      <require>
        <enum name="GL_ENV_MAP_SGIX"/>
        <enum name="GL_CUBE_MAP_SGIX"/>
        <enum name="GL_CUBE_MAP_ZP_SGIX"/>
        <enum name="GL_CUBE_MAP_ZN_SGIX"/>
        <enum name="GL_CUBE_MAP_XN_SGIX"/>
        <enum name="GL_CUBE_MAP_XP_SGIX"/>
        <enum name="GL_CUBE_MAP_YN_SGIX"/>
        <enum name="GL_CUBE_MAP_YP_SGIX"/>
        <enum name="GL_CUBE_MAP_BINDING_SGIX"/>
      </require>
    </extension>
    <extension name="GL_SGIX_cylinder_texgen" supported="gl">
    </extension>
    <extension name="GL_SGIX_datapipe" supported="gl">
      <require>
        <enum name="GL_GEOMETRY_BIT"/>
        <enum name="GL_IMAGE_BIT"/>
        <command name="glAddressSpace"/>
        <command name="glDataPipe"/>
      </require>
    </extension>
    <extension name="GL_SGIX_decimation" supported="gl">
    </extension>
    <extension name="GL_SGIX_dvc" supported="gl">
    </extension>
    <extension name="GL_SGIX_fog_blend" supported="gl">
      <require>
        <enum name="GL_FOG_BLEND_ALPHA_SGIX"/>
        <enum name="GL_FOG_BLEND_COLOR_SGIX"/>
      </require>
    </extension>
    <extension name="GL_SGIX_fog_factor_to_alpha" supported="gl">
    </extension>
    <extension name="GL_SGIX_fog_layers" supported="gl">
      <require>
        <enum name="GL_FOG_TYPE_SGIX"/>
        <enum name="GL_UNIFORM_SGIX"/>
        <enum name="GL_LAYERED_SGIX"/>
        <enum name="GL_FOG_GROUND_PLANE_SGIX"/>
        <enum name="GL_FOG_LAYERS_POINTS_SGIX"/>
        <enum name="GL_MAX_FOG_LAYERS_POINTS_SGIX"/>
        <command name="glFogLayersSGIX"/>
        <command name="glGetFogLayersSGIX"/>
      </require>
    </extension>
    <extension name="GL_SGIX_fog_patchy" supported="gl">
    </extension>
    <extension name="GL_SGIX_fog_scale" supported="gl">
      <require>
        <enum name="GL_FOG_SCALE_SGIX"/>
        <enum name="GL_FOG_SCALE_VALUE_SGIX"/>
      </require>
    </extension>
    <extension name="GL_SGIX_fog_texture" supported="gl">
      <require>
        <command name="glTextureFogSGIX"/>
      </require>
    </extension>
    <extension name="GL_SGIX_fragment_lighting_space" supported="gl">
      <require>
        <enum name="GL_EYE_SPACE_SGIX"/>
        <enum name="GL_TANGENT_SPACE_SGIX"/>
        <enum name="GL_OBJECT_SPACE_SGIX"/>
        <enum name="GL_FRAGMENT_LIGHT_SPACE_SGIX"/>
      </require>
    </extension>
    <extension name="GL_SGIX_fragment_specular_lighting" supported="gl">
      <require>
        <command name="glFragmentColorMaterialSGIX"/>
        <command name="glFragmentLightModelfSGIX"/>
        <command name="glFragmentLightModelfvSGIX"/>
        <command name="glFragmentLightModeliSGIX"/>
        <command name="glFragmentLightModelivSGIX"/>
        <command name="glFragmentLightfSGIX"/>
        <command name="glFragmentLightfvSGIX"/>
        <command name="glFragmentLightiSGIX"/>
        <command name="glFragmentLightivSGIX"/>
        <command name="glFragmentMaterialfSGIX"/>
        <command name="glFragmentMaterialfvSGIX"/>
        <command name="glFragmentMaterialiSGIX"/>
        <command name="glFragmentMaterialivSGIX"/>
        <command name="glGetFragmentLightfvSGIX"/>
        <command name="glGetFragmentLightivSGIX"/>
        <command name="glGetFragmentMaterialfvSGIX"/>
        <command name="glGetFragmentMaterialivSGIX"/>
      </require>
    </extension>
    <extension name="GL_SGIX_fragments_instrument" supported="gl">
      <require>
        <enum name="GL_FRAGMENTS_INSTRUMENT_SGIX"/>
        <enum name="GL_FRAGMENTS_INSTRUMENT_COUNTERS_SGIX"/>
        <enum name="GL_FRAGMENTS_INSTRUMENT_MAX_SGIX"/>
      </require>
    </extension>
    <extension name="GL_SGIX_icc_texture" supported="gl">
      <require>
        <enum name="GL_RGB_ICC_SGIX"/>
        <enum name="GL_RGBA_ICC_SGIX"/>
        <enum name="GL_ALPHA_ICC_SGIX"/>
        <enum name="GL_LUMINANCE_ICC_SGIX"/>
        <enum name="GL_INTENSITY_ICC_SGIX"/>
        <enum name="GL_LUMINANCE_ALPHA_ICC_SGIX"/>
        <enum name="GL_R5_G6_B5_ICC_SGIX"/>
        <enum name="GL_R5_G6_B5_A8_ICC_SGIX"/>
        <enum name="GL_ALPHA16_ICC_SGIX"/>
        <enum name="GL_LUMINANCE16_ICC_SGIX"/>
        <enum name="GL_INTENSITY16_ICC_SGIX"/>
        <enum name="GL_LUMINANCE16_ALPHA8_ICC_SGIX"/>
      </require>
    </extension>
    <extension name="GL_SGIX_image_compression" supported="gl">
    </extension>
    <extension name="GL_SGIX_impact_pixel_texture" supported="gl">
    </extension>
    <extension name="GL_SGIX_instrument_error" supported="gl">
    </extension>
    <extension name="GL_SGIX_line_quality_hint" supported="gl">
      <require>
        <enum name="GL_LINE_QUALITY_HINT_SGIX"/>
      </require>
    </extension>
    <extension name="GL_SGIX_mpeg1" supported="gl">
      <require>
        <command name="glAllocMPEGPredictorsSGIX"/>
        <command name="glDeleteMPEGPredictorsSGIX"/>
        <command name="glGenMPEGPredictorsSGIX"/>
        <command name="glGetMPEGParameterfvSGIX"/>
        <command name="glGetMPEGParameterivSGIX"/>
        <command name="glGetMPEGPredictorSGIX"/>
        <command name="glGetMPEGQuantTableubv"/>
        <command name="glIsMPEGPredictorSGIX"/>
        <command name="glMPEGPredictorSGIX"/>
        <command name="glMPEGQuantTableubv"/>
        <command name="glSwapMPEGPredictorsSGIX"/>
      </require>
    </extension>
    <extension name="GL_SGIX_mpeg2" supported="gl">
    </extension>
    <extension name="GL_SGIX_nonlinear_lighting_pervertex" supported="gl">
      <require>
        <command name="glGetNonlinLightfvSGIX"/>
        <command name="glGetNonlinMaterialfvSGIX"/>
        <command name="glNonlinLightfvSGIX"/>
        <command name="glNonlinMaterialfvSGIX"/>
      </require>
    </extension>
    <extension name="GL_SGIX_nurbs_eval" supported="gl">
      <require>
        <enum name="GL_MAP1_VERTEX_3_NURBS_SGIX"/>
        <enum name="GL_MAP1_VERTEX_4_NURBS_SGIX"/>
        <enum name="GL_MAP1_INDEX_NURBS_SGIX"/>
        <enum name="GL_MAP1_COLOR_4_NURBS_SGIX"/>
        <enum name="GL_MAP1_NORMAL_NURBS_SGIX"/>
        <enum name="GL_MAP1_TEXTURE_COORD_1_NURBS_SGIX"/>
        <enum name="GL_MAP1_TEXTURE_COORD_2_NURBS_SGIX"/>
        <enum name="GL_MAP1_TEXTURE_COORD_3_NURBS_SGIX"/>
        <enum name="GL_MAP1_TEXTURE_COORD_4_NURBS_SGIX"/>
        <enum name="GL_MAP2_VERTEX_3_NURBS_SGIX"/>
        <enum name="GL_MAP2_VERTEX_4_NURBS_SGIX"/>
        <enum name="GL_MAP2_INDEX_NURBS_SGIX"/>
        <enum name="GL_MAP2_COLOR_4_NURBS_SGIX"/>
        <enum name="GL_MAP2_NORMAL_NURBS_SGIX"/>
        <enum name="GL_MAP2_TEXTURE_COORD_1_NURBS_SGIX"/>
        <enum name="GL_MAP2_TEXTURE_COORD_2_NURBS_SGIX"/>
        <enum name="GL_MAP2_TEXTURE_COORD_3_NURBS_SGIX"/>
        <enum name="GL_MAP2_TEXTURE_COORD_4_NURBS_SGIX"/>
        <enum name="GL_NURBS_KNOT_COUNT_SGIX"/>
        <enum name="GL_NURBS_KNOT_VECTOR_SGIX"/>
      </require>
    </extension>
    <extension name="GL_SGIX_occlusion_instrument" supported="gl">
      <require>
        <enum name="GL_OCCLUSION_INSTRUMENT_SGIX"/>
      </require>
    </extension>
    <extension name="GL_SGIX_packed_6bytes" supported="gl">
    </extension>
    <extension name="GL_SGIX_pixel_texture_bits" supported="gl">
    </extension>
    <extension name="GL_SGIX_pixel_texture_lod" supported="gl">
    </extension>
    <extension name="GL_SGIX_quad_mesh" supported="gl">
      <require>
        <command name="glMeshBreadthSGIX"/>
        <command name="glMeshStrideSGIX"/>
      </require>
    </extension>
    <extension name="GL_SGIX_slim" supported="gl">
      <require>
        <enum name="GL_PACK_MAX_COMPRESSED_SIZE_SGIX"/>
        <enum name="GL_SLIM8U_SGIX"/>
        <enum name="GL_SLIM10U_SGIX"/>
        <enum name="GL_SLIM12S_SGIX"/>
      </require>
    </extension>
    <extension name="GL_SGIX_spotlight_cutoff" supported="gl">
      <require>
        <enum name="GL_SPOT_CUTOFF_DELTA_SGIX"/>
      </require>
    </extension>
    <extension name="GL_SGIX_subdiv_patch" supported="gl">
    </extension>
    <extension name="GL_SGIX_texture_mipmap_anisotropic" supported="gl">
      <require>
        <enum name="GL_TEXTURE_MIPMAP_ANISOTROPY_SGIX"/>
        <enum name="GL_MAX_MIPMAP_ANISOTROPY_SGIX"/>
      </require>
    </extension>
    <extension name="GL_SGIX_texture_phase" supported="gl">
      <require>
        <enum name="GL_PHASE_SGIX"/>
      </require>
    </extension>
    <extension name="GL_SGIX_texture_range" supported="gl">
      <require>
        <enum name="GL_RGB_SIGNED_SGIX"/>
        <enum name="GL_RGBA_SIGNED_SGIX"/>
        <enum name="GL_ALPHA_SIGNED_SGIX"/>
        <enum name="GL_LUMINANCE_SIGNED_SGIX"/>
        <enum name="GL_INTENSITY_SIGNED_SGIX"/>
        <enum name="GL_LUMINANCE_ALPHA_SIGNED_SGIX"/>
        <enum name="GL_RGB16_SIGNED_SGIX"/>
        <enum name="GL_RGBA16_SIGNED_SGIX"/>
        <enum name="GL_ALPHA16_SIGNED_SGIX"/>
        <enum name="GL_LUMINANCE16_SIGNED_SGIX"/>
        <enum name="GL_INTENSITY16_SIGNED_SGIX"/>
        <enum name="GL_LUMINANCE16_ALPHA16_SIGNED_SGIX"/>
        <enum name="GL_RGB_EXTENDED_RANGE_SGIX"/>
        <enum name="GL_RGBA_EXTENDED_RANGE_SGIX"/>
        <enum name="GL_ALPHA_EXTENDED_RANGE_SGIX"/>
        <enum name="GL_LUMINANCE_EXTENDED_RANGE_SGIX"/>
        <enum name="GL_INTENSITY_EXTENDED_RANGE_SGIX"/>
        <enum name="GL_LUMINANCE_ALPHA_EXTENDED_RANGE_SGIX"/>
        <enum name="GL_RGB16_EXTENDED_RANGE_SGIX"/>
        <enum name="GL_RGBA16_EXTENDED_RANGE_SGIX"/>
        <enum name="GL_ALPHA16_EXTENDED_RANGE_SGIX"/>
        <enum name="GL_LUMINANCE16_EXTENDED_RANGE_SGIX"/>
        <enum name="GL_INTENSITY16_EXTENDED_RANGE_SGIX"/>
        <enum name="GL_LUMINANCE16_ALPHA16_EXTENDED_RANGE_SGIX"/>
        <enum name="GL_MIN_LUMINANCE_SGIS"/>
        <enum name="GL_MAX_LUMINANCE_SGIS"/>
        <enum name="GL_MIN_INTENSITY_SGIS"/>
        <enum name="GL_MAX_INTENSITY_SGIS"/>
      </require>
    </extension>
    <extension name="GL_SGIX_texture_supersample" supported="gl">
    </extension>
    <extension name="GL_SGIX_vector_ops" supported="gl">
      <require>
        <command name="glGetVectorOperationSGIX"/>
        <command name="glVectorOperationSGIX"/>
      </require>
    </extension>
    <extension name="GL_SGIX_vertex_array_object" supported="gl">
      <require>
        <command name="glAreVertexArraysResidentSGIX"/>
        <command name="glBindVertexArraySGIX"/>
        <command name="glDeleteVertexArraysSGIX"/>
        <command name="glGenVertexArraysSGIX"/>
        <command name="glIsVertexArraySGIX"/>
        <command name="glPrioritizeVertexArraysSGIX"/>
      </require>
    </extension>
    <extension name="GL_SGIX_vertex_preclip_hint" supported="gl">
      <require>
        <enum name="GL_VERTEX_PRECLIP_SGIX"/>
        <enum name="GL_VERTEX_PRECLIP_HINT_SGIX"/>
      </require>
    </extension>
    <extension name="GL_SGI_complex" supported="gl">
    </extension>
    <extension name="GL_SGI_complex_type" supported="gl">
      <require>
        <enum name="GL_COMPLEX_UNSIGNED_BYTE_SGI"/>
        <enum name="GL_COMPLEX_BYTE_SGI"/>
        <enum name="GL_COMPLEX_UNSIGNED_SHORT_SGI"/>
        <enum name="GL_COMPLEX_SHORT_SGI"/>
        <enum name="GL_COMPLEX_UNSIGNED_INT_SGI"/>
        <enum name="GL_COMPLEX_INT_SGI"/>
        <enum name="GL_COMPLEX_FLOAT_SGI"/>
      </require>
    </extension>
    <extension name="GL_SGI_fft" supported="gl">
      <require>
        <enum name="GL_PIXEL_TRANSFORM_OPERATOR_SGI"/>
        <enum name="GL_CONVOLUTION_SGI"/>
        <enum name="GL_FFT_1D_SGI"/>
        <enum name="GL_PIXEL_TRANSFORM_SGI"/>
        <enum name="GL_MAX_FFT_WIDTH_SGI"/>
        <command name="glGetPixelTransformParameterfvSGI"/>
        <command name="glGetPixelTransformParameterivSGI"/>
        <command name="glPixelTransformParameterfSGI"/>
        <command name="glPixelTransformParameterfvSGI"/>
        <command name="glPixelTransformParameteriSGI"/>
        <command name="glPixelTransformParameterivSGI"/>
        <command name="glPixelTransformSGI"/>
      </require>
    </extension>
    <extension name="GL_SUN_read_video_pixels" supported="gl">
      <require>
        <command name="glReadVideoPixelsSUN"/>
      </require>
    </extension>
    <extension name="GL_WIN_scene_markerXXX" supported="gl">
    </extension>
    <extension name="GL_WIN_swap_hint" supported="gl">
      <require>
        <command name="glAddSwapHintRectWIN"/>
      </require>
    </extension>
    <extension name="GLX_ATI_pixel_format_float" supported="glx">
      <require>
        <enum name="GLX_RGBA_FLOAT_ATI_BIT"/>
      </require>
    </extension>
    <extension name="GLX_ATI_render_texture" supported="glx">
      <require>
        <enum name="GLX_BIND_TO_TEXTURE_RGB_ATI"/>
        <enum name="GLX_BIND_TO_TEXTURE_RGBA_ATI"/>
        <enum name="GLX_TEXTURE_FORMAT_ATI"/>
        <enum name="GLX_TEXTURE_TARGET_ATI"/>
        <enum name="GLX_MIPMAP_TEXTURE_ATI"/>
        <enum name="GLX_TEXTURE_RGB_ATI"/>
        <enum name="GLX_TEXTURE_RGBA_ATI"/>
        <enum name="GLX_NO_TEXTURE_ATI"/>
        <enum name="GLX_TEXTURE_CUBE_MAP_ATI"/>
        <enum name="GLX_TEXTURE_1D_ATI"/>
        <enum name="GLX_TEXTURE_2D_ATI"/>
        <enum name="GLX_MIPMAP_LEVEL_ATI"/>
        <enum name="GLX_CUBE_MAP_FACE_ATI"/>
        <enum name="GLX_TEXTURE_CUBE_MAP_POSITIVE_X_ATI"/>
        <enum name="GLX_TEXTURE_CUBE_MAP_NEGATIVE_X_ATI"/>
        <enum name="GLX_TEXTURE_CUBE_MAP_POSITIVE_Y_ATI"/>
        <enum name="GLX_TEXTURE_CUBE_MAP_NEGATIVE_Y_ATI"/>
        <enum name="GLX_TEXTURE_CUBE_MAP_POSITIVE_Z_ATI"/>
        <enum name="GLX_TEXTURE_CUBE_MAP_NEGATIVE_Z_ATI"/>
        <enum name="GLX_FRONT_LEFT_ATI"/>
        <enum name="GLX_FRONT_RIGHT_ATI"/>
        <enum name="GLX_BACK_LEFT_ATI"/>
        <enum name="GLX_BACK_RIGHT_ATI"/>
        <enum name="GLX_AUX0_ATI"/>
        <enum name="GLX_AUX1_ATI"/>
        <enum name="GLX_AUX2_ATI"/>
        <enum name="GLX_AUX3_ATI"/>
        <enum name="GLX_AUX4_ATI"/>
        <enum name="GLX_AUX5_ATI"/>
        <enum name="GLX_AUX6_ATI"/>
        <enum name="GLX_AUX7_ATI"/>
        <enum name="GLX_AUX8_ATI"/>
        <enum name="GLX_AUX9_ATI"/>
        <enum name="GLX_BIND_TO_TEXTURE_LUMINANCE_ATI"/>
        <enum name="GLX_BIND_TO_TEXTURE_INTENSITY_ATI"/>
        <command name="glXBindTexImageATI"/>
        <command name="glXDrawableAttribATI"/>
        <command name="glXReleaseTexImageATI"/>
      </require>
    </extension>
    <extension name="GLX_EXT_scene_marker" supported="glx">
    </extension>
    <extension name="GLX_NV_vertex_array_range" supported="glx">
      <require>
        <command name="glXAllocateMemoryNV"/>
        <command name="glXFreeMemoryNV"/>
      </require>
    </extension>
    <extension name="GLX_SGIS_color_range" supported="glx">
    </extension>
    <extension name="GLX_SUN_video_resize" supported="glx">
      <require>
        <enum name="GLX_VIDEO_RESIZE_SUN"/>
        <enum name="GL_VIDEO_RESIZE_COMPENSATION_SUN"/>
        <command name="glXGetVideoResizeSUN"/>
        <command name="glXVideoResizeSUN"/>
      </require>
    </extension>
  </extensions>
</registry>
