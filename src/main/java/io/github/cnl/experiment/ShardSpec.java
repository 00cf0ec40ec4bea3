package io.github.cnl.experiment;

import java.util.ArrayList;
import java.util.List;

/**
 * One of N parts of a sweep, for a cluster array job: part {@code index} (1 to N) holds the
 * episodes at positions index - 1, index - 1 + N, index - 1 + 2N, ... of the sorted list of
 * (cell, episode). Dealing them out in turn spreads cheap and costly cells over all parts; the N
 * parts are disjoint and together hold every episode.
 *
 * @param index the part, from 1 to count
 * @param count the number of parts, at least 1
 */
public record ShardSpec(int index, int count) {

    /** The whole sweep: part 1 of 1. */
    public static final ShardSpec WHOLE = new ShardSpec(1, 1);

    /**
     * Validates the part.
     *
     * @param index the part, from 1 to count
     * @param count the number of parts, at least 1
     * @throws IllegalArgumentException if count &lt; 1 or index is not in [1, count]
     */
    public ShardSpec {
        if (count < 1) {
            throw new IllegalArgumentException("shard count must be >= 1, got " + count);
        }
        if (index < 1 || index > count) {
            throw new IllegalArgumentException("shard index must be in [1, " + count + "], got " + index);
        }
    }

    /**
     * Parses {@code i/N}, e.g. {@code 2/8}.
     *
     * @param text the shard
     * @return the part
     * @throws IllegalArgumentException if the text is not two integers i/N with 1 &lt;= i &lt;= N
     */
    public static ShardSpec parse(String text) {
        String[] parts = text == null ? new String[0] : text.trim().split("/", -1);
        if (parts.length != 2) {
            throw new IllegalArgumentException("shard must be i/N with 1 <= i <= N, e.g. 2/8, got '" + text + "'");
        }
        try {
            return new ShardSpec(Integer.parseInt(parts[0].trim()), Integer.parseInt(parts[1].trim()));
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("shard must be i/N with 1 <= i <= N, e.g. 2/8, got '" + text + "'");
        }
    }

    /** {@return whether this is the whole sweep} */
    public boolean isWhole() {
        return count == 1;
    }

    /**
     * This part of a sorted list.
     *
     * @param sorted the whole list, in its canonical order
     * @param <T> the element type
     * @return the elements at positions index - 1 + k * count
     */
    public <T> List<T> select(List<T> sorted) {
        List<T> part = new ArrayList<>();
        for (int i = index - 1; i < sorted.size(); i += count) {
            part.add(sorted.get(i));
        }
        return List.copyOf(part);
    }

    /** {@return {@code i/N}} */
    @Override
    public String toString() {
        return index + "/" + count;
    }
}
