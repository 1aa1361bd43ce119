// The kernels' declarations, included by kernels.hpp into the namespace of each build and of the dispatcher. No
// include guard: each inclusion declares them in another namespace.

// C = A * B for column-major float matrices (Eigen's blocked product); a: m x k, b: k x n, c: m x n (written).
void matmul(const float* a, const float* b, float* c, long m, long k, long n);

// A convolution of one input channel with padding 1 and stride 1, direct rather than im2col + product (an im2col
// matrix of one channel is 27 single floats a position); a 0/1 input (a C-map) takes table lookups instead of products.
// x: the grid n[0] x n[1] x n[2], row-major; taps[j] is 3 on the kernel's axes and 1 elsewhere (a 2-D grid is passed as
// 1 x n0 x n1); w: out x taps, column-major (PyTorch's kernel order); b: out. Writes ReLU(conv) into y: out x
// positions, column-major (channels-last). scratch: at least out * n[2] + the padded grid's size floats.
void conv_one_channel(const float* x, const int* n, const int* taps, const float* w, const float* b, int out, float* y,
                      float* scratch);

// A ReLU MLP with one output, the generated cost-to-go: layer i (of `layers`) maps out[i-1] (in, for the first) inputs
// to out[i] with w[i] (row-major, out x in; wc[i] the same column-major, where given, for a product that skips the
// ReLU's zeros) and b[i]; every layer but the last is followed by a ReLU, and the last has one output. Returns the
// value at x and, when grad is not null, writes its gradient with respect to x (in floats).
// scratch: at least kMlpScratch floats. Layers 1 to kMlpMaxLayers, widths (and inputs) at most kMlpMaxWidth.
float mlp(const MlpView& net, const float* x, float* grad, float* scratch);
