package io.github.cnl.experiment;

import java.util.Objects;

/**
 * One episode that a plan is to run.
 *
 * @param key its cell and episode
 * @param seed its seed, derived by a {@link SeedPlan}
 */
public record PlannedEpisode(EpisodeKey key, long seed) implements Comparable<PlannedEpisode> {

    /**
     * Checks that the key is there.
     *
     * @param key its cell and episode
     * @param seed its seed, derived by a {@link SeedPlan}
     */
    public PlannedEpisode {
        Objects.requireNonNull(key, "key");
    }

    /** {@return the cell} */
    public Cell cell() {
        return key.cell();
    }

    /** {@return the episode number} */
    public int episode() {
        return key.episode();
    }

    /** By key. */
    @Override
    public int compareTo(PlannedEpisode other) {
        return key.compareTo(other.key);
    }
}
