package io.github.cnl.core;

import java.util.Arrays;
import java.util.random.RandomGenerator;

/**
 * The one source of randomness of cnl: a xoshiro256** generator whose whole state is four
 * {@code long}s, seeded through SplitMix64, so that a learner can be saved and continue exactly.
 *
 * <p>Doubles are {@code (nextLong() >>> 11) * 2^-53}; Gaussian deviates are the
 * {@link RandomGenerator} default (McFarland's modified ziggurat), which draws from
 * {@link #nextLong()} only and caches nothing, so the whole state is {@link #state()}.
 * Not thread-safe: each learner, exploration or episode owns its own instance.
 */
public final class SeededRandom implements RandomGenerator {

    private long s0;
    private long s1;
    private long s2;
    private long s3;

    /**
     * A generator seeded from {@code seed}; the same seed gives the same sequence.
     *
     * @param seed any value
     */
    public SeededRandom(long seed) {
        long x = seed;
        x += 0x9E3779B97F4A7C15L;
        s0 = mix(x);
        x += 0x9E3779B97F4A7C15L;
        s1 = mix(x);
        x += 0x9E3779B97F4A7C15L;
        s2 = mix(x);
        x += 0x9E3779B97F4A7C15L;
        s3 = mix(x);
    }

    private SeededRandom(long[] state) {
        s0 = state[0];
        s1 = state[1];
        s2 = state[2];
        s3 = state[3];
    }

    /**
     * A generator that continues from a state returned by {@link #state()}.
     *
     * @param state four longs, not all zero
     * @return the restored generator
     * @throws IllegalArgumentException if the state is not four longs or is all zero
     */
    public static SeededRandom fromState(long[] state) {
        if (state == null || state.length != 4) {
            throw new IllegalArgumentException("random state must be 4 longs, got "
                    + (state == null ? "null" : state.length));
        }
        if (state[0] == 0 && state[1] == 0 && state[2] == 0 && state[3] == 0) {
            throw new IllegalArgumentException("random state must not be all zero");
        }
        return new SeededRandom(state.clone());
    }

    /**
     * A seed derived deterministically from a base seed and a list of indices (a sweep's cell and
     * episode number, say), well mixed so that neighbouring indices give unrelated streams.
     *
     * @param base the base seed
     * @param indices the indices to mix in, in order
     * @return the derived seed
     */
    public static long derive(long base, long... indices) {
        long h = mix(base + 0x9E3779B97F4A7C15L);
        for (long index : indices) {
            h = mix(h ^ mix(index + 0xBF58476D1CE4E5B9L));
        }
        return h;
    }

    /** {@return a copy of the four state words} */
    public long[] state() {
        return new long[] {s0, s1, s2, s3};
    }

    /** {@return a new generator in the same state as this one} */
    public SeededRandom copy() {
        return new SeededRandom(state());
    }

    @Override
    public long nextLong() {
        long result = Long.rotateLeft(s1 * 5, 7) * 9;
        long t = s1 << 17;
        s2 ^= s0;
        s3 ^= s1;
        s1 ^= s2;
        s0 ^= s3;
        s2 ^= t;
        s3 = Long.rotateLeft(s3, 45);
        return result;
    }

    @Override
    public double nextDouble() {
        return (nextLong() >>> 11) * 0x1.0p-53;
    }

    private static long mix(long z) {
        z = (z ^ (z >>> 30)) * 0xBF58476D1CE4E5B9L;
        z = (z ^ (z >>> 27)) * 0x94D049BB133111EBL;
        return z ^ (z >>> 31);
    }

    @Override
    public String toString() {
        return "SeededRandom" + Arrays.toString(state());
    }
}
