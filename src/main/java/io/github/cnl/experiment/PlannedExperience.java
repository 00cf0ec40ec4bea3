package io.github.cnl.experiment;

import java.util.Objects;

/**
 * One experience that a plan is to run.
 *
 * @param key its cell and episode
 * @param seed its seed, derived by a {@link SeedPlan}
 */
public record PlannedExperience(ExperienceKey key, long seed) implements Comparable<PlannedExperience> {

    /**
     * Checks that the key is there.
     *
     * @param key its cell and episode
     * @param seed its seed, derived by a {@link SeedPlan}
     */
    public PlannedExperience {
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
    public int compareTo(PlannedExperience other) {
        return key.compareTo(other.key);
    }
}
