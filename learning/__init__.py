"""Everything torch: datasets, augmentation, models, training, the learned policy.

torch is imported only inside this package. The learned CNN+MLP policy of the paper arrives with
the learning issue; `controller.type: policy` reports that until then.
"""
