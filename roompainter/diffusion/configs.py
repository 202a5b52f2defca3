"""Model configurations embedded in code: the full-size SDXL architecture (for `sdxl-random`, which builds it with
random weights so a GPU can time the real compute without a download) and the tiny SDXL-shaped models that
tests and CPU runs use. Facts from the published SDXL-base-1.0 and controlnet-depth-sdxl-1.0 configs.
"""
from __future__ import annotations

SDXL_UNET = dict(
    sample_size=128, in_channels=4, out_channels=4, center_input_sample=False, flip_sin_to_cos=True, freq_shift=0,
    down_block_types=("DownBlock2D", "CrossAttnDownBlock2D", "CrossAttnDownBlock2D"),
    mid_block_type="UNetMidBlock2DCrossAttn",
    up_block_types=("CrossAttnUpBlock2D", "CrossAttnUpBlock2D", "UpBlock2D"),
    only_cross_attention=False, block_out_channels=(320, 640, 1280), layers_per_block=2, downsample_padding=1,
    mid_block_scale_factor=1, act_fn="silu", norm_num_groups=32, norm_eps=1e-5, cross_attention_dim=2048,
    transformer_layers_per_block=(1, 2, 10), attention_head_dim=(5, 10, 20), use_linear_projection=True,
    addition_embed_type="text_time", addition_time_embed_dim=256, projection_class_embeddings_input_dim=2816,
)

SDXL_CONTROLNET = dict(
    in_channels=4, conditioning_channels=3, flip_sin_to_cos=True, freq_shift=0,
    down_block_types=("DownBlock2D", "CrossAttnDownBlock2D", "CrossAttnDownBlock2D"),
    only_cross_attention=False, block_out_channels=(320, 640, 1280), layers_per_block=2, downsample_padding=1,
    mid_block_scale_factor=1, act_fn="silu", norm_num_groups=32, norm_eps=1e-5, cross_attention_dim=2048,
    transformer_layers_per_block=(1, 2, 10), attention_head_dim=(5, 10, 20), use_linear_projection=True,
    addition_embed_type="text_time", addition_time_embed_dim=256, projection_class_embeddings_input_dim=2816,
    conditioning_embedding_out_channels=(16, 32, 96, 256),
)

SDXL_VAE = dict(
    in_channels=3, out_channels=3, latent_channels=4, block_out_channels=(128, 256, 512, 512), layers_per_block=2,
    down_block_types=("DownEncoderBlock2D",) * 4, up_block_types=("UpDecoderBlock2D",) * 4, act_fn="silu",
    norm_num_groups=32, sample_size=1024, scaling_factor=0.13025, force_upcast=True,
)

SDXL_TEXT_1 = dict(hidden_size=768, intermediate_size=3072, num_attention_heads=12, num_hidden_layers=12,
                   hidden_act="quick_gelu", vocab_size=49408, max_position_embeddings=77, projection_dim=768)
SDXL_TEXT_2 = dict(hidden_size=1280, intermediate_size=5120, num_attention_heads=20, num_hidden_layers=32,
                   hidden_act="gelu", vocab_size=49408, max_position_embeddings=77, projection_dim=1280)

# The SD 1.5 architecture (stable-diffusion-v1-5 and control_v11f1p_sd15_depth), for `sd15-random`.
SD15_UNET = dict(
    sample_size=64, in_channels=4, out_channels=4, flip_sin_to_cos=True, freq_shift=0,
    down_block_types=("CrossAttnDownBlock2D", "CrossAttnDownBlock2D", "CrossAttnDownBlock2D", "DownBlock2D"),
    up_block_types=("UpBlock2D", "CrossAttnUpBlock2D", "CrossAttnUpBlock2D", "CrossAttnUpBlock2D"),
    block_out_channels=(320, 640, 1280, 1280), layers_per_block=2, downsample_padding=1, mid_block_scale_factor=1,
    act_fn="silu", norm_num_groups=32, norm_eps=1e-5, cross_attention_dim=768, attention_head_dim=8,
)
SD15_CONTROLNET = dict(
    in_channels=4, conditioning_channels=3, flip_sin_to_cos=True, freq_shift=0,
    down_block_types=("CrossAttnDownBlock2D", "CrossAttnDownBlock2D", "CrossAttnDownBlock2D", "DownBlock2D"),
    block_out_channels=(320, 640, 1280, 1280), layers_per_block=2, downsample_padding=1, mid_block_scale_factor=1,
    act_fn="silu", norm_num_groups=32, norm_eps=1e-5, cross_attention_dim=768, attention_head_dim=8,
    conditioning_embedding_out_channels=(16, 32, 96, 256),
)
SD15_VAE = dict(SDXL_VAE, sample_size=512, scaling_factor=0.18215, force_upcast=False)
SD15_TEXT = dict(SDXL_TEXT_1)

# Stable Diffusion's noise schedule (shared by SDXL and SD 1.5).
SCHEDULER = dict(num_train_timesteps=1000, beta_start=0.00085, beta_end=0.012, beta_schedule="scaled_linear",
                 timestep_spacing="leading", steps_offset=1, clip_sample=False, prediction_type="epsilon")

# Tiny SDXL-shaped models: two UNet levels of 32/64 channels, 32-wide text encoders (cross-attention 64 =
# 32 + 32, pooled 32 + 6 time ids x 8 = 80), and a narrow four-level VAE that keeps the real x8 downsampling.
TINY_UNET = dict(
    sample_size=32, in_channels=4, out_channels=4, down_block_types=("DownBlock2D", "CrossAttnDownBlock2D"),
    up_block_types=("CrossAttnUpBlock2D", "UpBlock2D"), block_out_channels=(32, 64), layers_per_block=2,
    attention_head_dim=(2, 4), use_linear_projection=True, addition_embed_type="text_time",
    addition_time_embed_dim=8, transformer_layers_per_block=(1, 1), projection_class_embeddings_input_dim=80,
    cross_attention_dim=64, norm_num_groups=32,
)
TINY_CONTROLNET_EMBED = (16, 32, 32, 32)
# Four groups: every norm group holds at least two channels, as the constructed VAE needs (tiny_vae.py).
TINY_VAE = dict(
    in_channels=3, out_channels=3, latent_channels=4, block_out_channels=(8, 16, 32, 32), layers_per_block=1,
    down_block_types=("DownEncoderBlock2D",) * 4, up_block_types=("UpDecoderBlock2D",) * 4, norm_num_groups=4,
    sample_size=256, scaling_factor=2.0, force_upcast=False,
)
TINY_TEXT = dict(hidden_size=32, intermediate_size=37, num_attention_heads=4, num_hidden_layers=5, hidden_act="gelu",
                 max_position_embeddings=77, projection_dim=32)

# The demo model (`--model demo`, trained here on procedural rooms: roompainter/training): three UNet levels of
# 32/64/96 channels with one resnet each (faster per step on a CPU than tiny's two levels of two), tiny's text
# width and ControlNet embedding, and tiny's VAE architecture with trained weights.
DEMO_UNET = dict(
    TINY_UNET, down_block_types=("DownBlock2D", "CrossAttnDownBlock2D", "CrossAttnDownBlock2D"),
    up_block_types=("CrossAttnUpBlock2D", "CrossAttnUpBlock2D", "UpBlock2D"), block_out_channels=(32, 64, 96),
    layers_per_block=1, attention_head_dim=(2, 4, 6), transformer_layers_per_block=(1, 1, 1),
)
DEMO_TEXT = TINY_TEXT
# Words the demo tokenizer keeps whole (every word of the training prompts and a few common ones); any other
# word falls back to its letters.
DEMO_WORDS = (
    "a an the with and without of in style furniture view front side rear top down chinese japanese industrial "
    "scandinavian modern rustic bedroom room living study kitchen bathroom office double single bed night table "
    "lamp wardrobe desk chair bookshelf armchair floor sofa cabinet counter fridge shelf stool dresser mirror "
    "wall ceiling door window red leather wood wooden metal fabric white black blue green grey brown"
).split()
