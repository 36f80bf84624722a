"""Shared by the restart studies (restart/run.py, restart-impact/run.py): a finished run's final
grains as a bed file.
"""
import glob, hashlib, json, os


def write_state_bed(state, out, note):
    """Writes the final grains of the run in `state` as OUT/state.bed.csv with a .json sidecar
    (the CI bed's metadata, the new content hash and grain count, and `note`); returns its path."""
    result = json.load(open(os.path.join(state, 'result.json')))
    recipe = result['provenance']['bed_recipe_hash']
    meta_path = glob.glob(os.path.join('beds', 'ci-5mm-%s.bed.json' % recipe[:16]))[0]
    text = open(os.path.join(state, 'snapshots', 'final.csv')).read()
    meta = json.load(open(meta_path))
    meta['content_hash'] = hashlib.sha256(text.encode()).hexdigest()
    meta['n_grains'] = text.count('\n') - 1
    meta.setdefault('notes', []).append(note)
    bed = os.path.join(out, 'state.bed.csv')
    open(bed, 'w').write(text)
    json.dump(meta, open(os.path.join(out, 'state.bed.json'), 'w'), indent=1)
    return bed
