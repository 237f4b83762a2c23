lwm_add_plugin(lwm_upsample_linear KIND upsample NAME linear SOURCES linear_upsampler.cpp)
