package io.github.cnl.experiment;

import java.util.Comparator;
import java.util.Objects;

/**
 * What identifies one episode of a plan: its cell and its episode number.
 *
 * @param cell the configuration
 * @param episode the episode's number within the cell, from 0
 */
public record EpisodeKey(Cell cell, int episode) implements Comparable<EpisodeKey> {

    private static final Comparator<EpisodeKey> ORDER =
            Comparator.comparing(EpisodeKey::cell).thenComparingInt(EpisodeKey::episode);

    /**
     * Validates the key.
     *
     * @param cell the configuration
     * @param episode the episode's number within the cell, from 0
     * @throws IllegalArgumentException if episode is negative
     */
    public EpisodeKey {
        Objects.requireNonNull(cell, "cell");
        if (episode < 0) {
            throw new IllegalArgumentException("episode must be >= 0, got " + episode);
        }
    }

    /** By cell, then episode. */
    @Override
    public int compareTo(EpisodeKey other) {
        return ORDER.compare(this, other);
    }

    /** @return the cell and episode, for messages */
    @Override
    public String toString() {
        return cell + " episode=" + episode;
    }
}
