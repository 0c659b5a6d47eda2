"""The document target: the model's equations for a frame, as Markdown (with LaTeX) or LaTeX."""
