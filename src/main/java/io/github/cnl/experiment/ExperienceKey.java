package io.github.cnl.experiment;

import java.util.Comparator;
import java.util.Objects;

/**
 * What identifies one experience of a plan: its cell and its episode number.
 *
 * @param cell the configuration
 * @param episode the experience's number within the cell, from 0
 */
public record ExperienceKey(Cell cell, int episode) implements Comparable<ExperienceKey> {

    private static final Comparator<ExperienceKey> ORDER =
            Comparator.comparing(ExperienceKey::cell).thenComparingInt(ExperienceKey::episode);

    /**
     * Validates the key.
     *
     * @param cell the configuration
     * @param episode the experience's number within the cell, from 0
     * @throws IllegalArgumentException if episode is negative
     */
    public ExperienceKey {
        Objects.requireNonNull(cell, "cell");
        if (episode < 0) {
            throw new IllegalArgumentException("episode must be >= 0, got " + episode);
        }
    }

    /** By cell, then episode. */
    @Override
    public int compareTo(ExperienceKey other) {
        return ORDER.compare(this, other);
    }

    /** @return the cell and episode, for messages */
    @Override
    public String toString() {
        return cell + " episode=" + episode;
    }
}
