// Whole numbers that the buffers hold as floats (a material's kind and
// flags, the ladder's taps and width), made integers.
#ifndef ILLUM_WHOLE_NUMBERS_GLSL
#define ILLUM_WHOLE_NUMBERS_GLSL

// int(x) for a whole number x below 2^22 in magnitude, read from the bits of
// x + 1.5 * 2^23, whose last 23 bits then hold x + 2^22: Mesa 25's lavapipe
// converts a vector of floats to integers one lane at a time.
int wholeToInt(float x) {
    precise float biased = x + 12582912.0;
    return floatBitsToInt(biased) - 0x4B400000;
}

#endif
